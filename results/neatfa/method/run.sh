#!/usr/bin/env bash
# The methodology study (method.md): 5 runs (seeds 1-5) of each variant in configs/, run in
# seed-major order so that a partial study covers every variant. A finished run (its
# champion-eval.csv written) is skipped; an interrupted one is resumed from its checkpoint.
# Usage: results/neatfa/method/run.sh [FORAGE_BINARY]   (from any folder; -j 2)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
forage=${1:-$here/../../../build/release/experiments/forage}
variants=(base dense common fixed ten-trials no-held-out dense-common)
for seed in 1 2 3 4 5; do
  for v in "${variants[@]}"; do
    out=$here/runs/$v-$seed
    [ -f "$out/champion-eval.csv" ] && continue
    resume=()
    [ -f "$out/checkpoint.json" ] && resume=(--resume)
    echo "== $v, seed $seed" >&2
    "$forage" evolve neatfa --config "$here/configs/$v.toml" --seed "$seed" --out "$out" -j 2 \
      "${resume[@]}"
  done
done

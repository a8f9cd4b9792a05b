#!/usr/bin/env bash
# The tuning runs behind results/cpfa (nice: the cores are shared). Each writes
# results/cpfa/runs/NAME/{generations.csv,best.toml,config.toml}.
set -euo pipefail
cd "$(dirname "$0")/../.."
forage=build/release/experiments/forage
for name in "$@"; do
  nice "$forage" evolve cpfa --config "algorithms/cpfa/tuning/$name.toml" \
    --out "results/cpfa/runs/$name" --threads 2 --seed 1
done

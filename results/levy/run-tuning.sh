#!/usr/bin/env bash
# The tuning runs behind results/levy (nice: the cores are shared). Each writes
# results/levy/runs/NAME/{generations.csv,best.toml,config.toml}; tuned-6-semi-clustered.toml is
# the best.toml of ga-6-semi.
set -euo pipefail
cd "$(dirname "$0")/../.."
forage=build/release/experiments/forage
for name in "$@"; do
  nice "$forage" evolve levy --config "algorithms/levy/tuning/$name.toml" \
    --out "results/levy/runs/$name" --threads 2 --seed 1
done

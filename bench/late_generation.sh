#!/usr/bin/env bash
# Times late generations of a NeatFA evolution at the paper's 10 trials a genome: a copy of
# experiment 1's committed run at one swarm size (checkpointed at generation 120, trained with
# 3 trials) resumed for two generations. Evolved robots follow walls and have grown networks,
# so their robot-ticks cost what generation 0's (bench/mpi_scaling.sh) do not (docs/profile.md).
# The copy's checkpoint gets the new configuration text, which a resume otherwise refuses.
#   bench/late_generation.sh [THREADS] [ROBOTS]   (default 2 threads, 6 robots: any swarm size
#   experiment 1 trained, 2-30; prints each generation's wall seconds)
set -euo pipefail
cd "$(dirname "$0")/.."
threads=${1:-2}
bin=${FORAGE_BIN:-build/release/experiments/forage}
run=results/experiment1/controllers/neatfa-semi-clustered-${2:-6}
[[ -d $run ]] || { echo "late_generation.sh: no committed run $run" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$run" "$work/run"
last=$(tail -n 1 "$work/run/timing.csv" | cut -d, -f1)  # the last generation done
# The generations done (last + 1) and two more, at the paper's trials.
sed -i -e "s/^generations = .*/generations = $((last + 1 + 2))/" -e 's/^trials = .*/trials = 10/' \
  "$work/run/config.toml"
/usr/bin/env python3 - "$work/run" <<'PY'
import json, sys
run = sys.argv[1]
ck = json.load(open(f"{run}/checkpoint.json"))
ck["config_text"] = open(f"{run}/config.toml").read()
json.dump(ck, open(f"{run}/checkpoint.json", "w"))
PY
FORAGE_QUIET=1 "$bin" evolve neatfa --config "$work/run/config.toml" --out "$work/run" --resume \
  --threads "$threads" >/dev/null
tail -n 3 "$work/run/timing.csv" | awk -F, 'NR == 1 { t = $2; next }
  { printf "generation %d: %.2f s\n", $1, $2 - t; t = $2 }'

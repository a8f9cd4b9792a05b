#!/usr/bin/env bash
# Re-measures parameter sets on held-out environments (master seed 1000, never used in
# tuning): prints "name distribution mean sd" of percent collected, K trials each.
#   measure.sh K DISTRIBUTION PARAMS_FILE...
set -euo pipefail
cd "$(dirname "$0")/../.."
k=$1 d=$2
shift 2
for p in "$@"; do
  nice build/release/experiments/forage run -a cpfa --params "$p" -d "$d" -n 6 -k "$k" -s 1000 \
    -j 2 --json | python3 -c "
import json, sys
j = json.load(sys.stdin)
print(f\"$p $d {j['percent_collected_mean']:.2f} {j['percent_collected_std']:.2f}\")"
done

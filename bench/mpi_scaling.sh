#!/usr/bin/env bash
# Times one paper-scale NeatFA generation (100 genomes x 10 trials x 6 robots x 1,800 s) with
# threads and with MPI ranks, and prints the speed-ups: the figures of docs/cluster.md.
#   bench/mpi_scaling.sh [REPEATS]   (default 3, medians; a generation is about a core-minute)
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=${1:-3}
bin=${FORAGE_BIN:-build/release/experiments/forage}
mpirun=(mpirun --oversubscribe --allow-run-as-root)
export FORAGE_QUIET=1 OMPI_MCA_btl_vader_single_copy_mechanism=none
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat >"$work/config.toml" <<'TOML'
[evolution]
seed = 1
generations = 1
robots = 6
distributions = ["semi-clustered"]
trials = 10
environments = "fresh"
final_trials = 0
[neat]
population_size = 100
TOML

# Prints the median wall seconds of generation 0 (timing.csv) over the repeats.
# generation_seconds NAME THREADS [LAUNCHER...]
generation_seconds() {
  local name=$1 threads=$2
  shift 2
  for r in $(seq "$repeats"); do
    rm -rf "$work/out"
    "$@" "$bin" evolve neatfa --config "$work/config.toml" --out "$work/out" --threads "$threads" \
      >/dev/null 2>&1
    sed -n 2p "$work/out/timing.csv" | cut -d, -f2
    cp "$work/out/generations.csv" "$work/$name.csv"  # every way must give the same generation
  done | sort -g | awk -v n="$repeats" '{ t[NR] = $1 } END { print t[int((n + 1) / 2)] }'
}

one=$(generation_seconds one 1)
two_threads=$(generation_seconds threads2 2)
rank=$(generation_seconds rank1 1 "${mpirun[@]}" -np 1)
two_ranks=$(generation_seconds ranks2 1 "${mpirun[@]}" -np 2)
for f in "$work"/*.csv; do cmp -s "$f" "$work/one.csv" || echo "DIFFERENT RESULTS: $f"; done
printf '%-20s %8s s\n' "1 thread" "$one" "2 threads" "$two_threads" "1 rank x 1 thread" "$rank" \
  "2 ranks x 1 thread" "$two_ranks"
awk -v r1="$rank" -v r2="$two_ranks" -v t2="$two_threads" 'BEGIN {
  printf "2 ranks vs 1 rank: %.2fx faster; MPI against threads at 2 cores: %+.1f%% time\n",
         r1 / r2, 100 * (r2 / t2 - 1) }'

#!/usr/bin/env python3
"""DDSA across swarm sizes and distributions (issue 9): percent collected (mean, sd over the
trials) and seeds delivered per robot, as a markdown table on stdout.

    scripts/ddsa_behaviour.py [--trials 10] [--seed 1] [--set key=value ...] [--forage PATH]

Every trial's seed is derived from the master seed (`forage run --seed`), so the table is
reproducible; extra --set options are passed to the algorithm.
"""
import argparse
import json
import pathlib
import subprocess

SIZES = [2, 4, 6, 8, 10, 15, 20, 25, 30]
DISTRIBUTIONS = ["random", "semi-clustered", "clustered"]
FORAGE = pathlib.Path(__file__).resolve().parent.parent / "forage"


def run(forage, distribution, robots, trials, seed, settings):
    cmd = [str(forage), "run", "--algorithm", "ddsa", "--distribution", distribution,
           "--robots", str(robots), "--trials", str(trials), "--seed", str(seed), "--json"]
    for s in settings:
        cmd += ["--set", s]
    return json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trials", type=int, default=10)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--set", dest="settings", action="append", default=[])
    ap.add_argument("--forage", default=str(FORAGE), help="the forage binary (default: ./forage)")
    args = ap.parse_args()
    header = "| robots | " + " | ".join(
        f"{d}: % collected | {d}: per robot" for d in DISTRIBUTIONS) + " |"
    print(header)
    print("|" + "---|" * (1 + 2 * len(DISTRIBUTIONS)))
    for n in SIZES:
        cells = []
        for d in DISTRIBUTIONS:
            j = run(args.forage, d, n, args.trials, args.seed, args.settings)
            cells.append(f"{j['percent_collected_mean']:.1f} ± {j['percent_collected_std']:.1f}")
            cells.append(f"{j['seeds_collected_mean'] / n:.1f}")
        print(f"| {n} | " + " | ".join(cells) + " |", flush=True)


if __name__ == "__main__":
    main()

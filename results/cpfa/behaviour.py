#!/usr/bin/python3
"""The measurements that results/cpfa/behaviour.md narrates, made anew at the committed code:
writes results/cpfa/behaviour-measurements.md (step `cpfa-behaviour` of
scripts/regenerate-results, after the tuned sets; about a minute on 2 cores).

    results/cpfa/behaviour.py [--forage PATH] [--usage PATH] [--out FILE]

- The published set, 10 trials a distribution, master seed 1 (`forage run`).
- The published and the three tuned sets on 20 held-out trials a distribution (master seed
  1000, never used in tuning).
- How each set uses pheromones and site fidelity (`cpfa_usage`, 10 trials, seed 1), each set
  on every distribution (a tuned set's own distribution first).
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from script_support import (ROOT, UserError, forage_json, run_main, run_tool,  # noqa: E402
                            write_text)

DISTRIBUTIONS = ["random", "semi-clustered", "clustered"]
TUNED = {d: f"results/cpfa/tuned-6-{d}.toml" for d in DISTRIBUTIONS}


def run(forage, params, distribution, trials, seed):
    return forage_json([forage, "run", "-a", "cpfa", "--params", params, "-d", distribution,
                        "-n", "6", "-k", str(trials), "-s", str(seed), "-j", "2", "--json"])


def usage_rows(usage, params):
    """cpfa_usage's table rows (without its header), by distribution."""
    out = run_tool([usage, "--params", params, "--trials", "10", "--seed", "1"])
    rows = [line for line in out.splitlines() if line.startswith("| ")][1:]
    return {line.split("|")[1].strip(): line for line in rows}


def report(forage, usage):
    lines = ["# CPFA behaviour: the measurements", "",
             "Made by `results/cpfa/behaviour.py` (6 robots, kinematic physics, 1800 s trials); "
             "`behaviour.md` narrates them.", "",
             "## Published set, 10 trials, master seed 1", "",
             "| distribution | percent collected, mean ± sd | fitness percent | min – max |",
             "|---|---|---|---|"]
    for d in DISTRIBUTIONS:
        j = run(forage, "published", d, 10, 1)
        per = [t["percent_collected"] for t in j["per_trial"]]
        lines.append(f"| {d} | {j['percent_collected_mean']:.2f} ± "
                     f"{j['percent_collected_std']:.2f} | {j['fitness_percent_mean']:.2f} | "
                     f"{min(per):.1f} – {max(per):.1f} |")
    lines += ["", "## Held-out: 20 trials a distribution, master seed 1000", "",
              "| set \\ measured on | " + " | ".join(DISTRIBUTIONS) + " |",
              "|---|" + "---|" * len(DISTRIBUTIONS)]
    for name, params in [("published", "published")] + [(f"tuned-6-{d}", TUNED[d])
                                                         for d in DISTRIBUTIONS]:
        cells = []
        for d in DISTRIBUTIONS:
            j = run(forage, params, d, 20, 1000)
            cells.append(f"{j['percent_collected_mean']:.2f} ± {j['percent_collected_std']:.2f}")
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    header = ("| set | distribution | percent collected | pheromones laid | fidelity departures | "
              "pheromone departures | uninformed departures | searches given up |")
    lines += ["", "## Pheromones and site fidelity (`cpfa_usage`, 10 trials, seed 1)", "",
              "Counts per trial, mean ± sd: pheromones laid, departures by site fidelity, by a "
              "pheromone and uninformed (after the start), searches given up (p_r).", "",
              header, "|---|---|---|---|---|---|---|---|"]
    for name, params, own in [("published", "published", None)] + [
            (f"tuned-6-{d}", TUNED[d], d) for d in DISTRIBUTIONS]:
        rows = usage_rows(usage, params)
        for d in sorted(DISTRIBUTIONS, key=lambda d: d != own):
            lines.append(f"| {name} " + rows[d])
    return "\n".join(lines) + "\n"


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--forage", default="build/release/experiments/forage")
    p.add_argument("--usage", default="build/release/algorithms/cpfa/cpfa_usage")
    p.add_argument("--out", default="results/cpfa/behaviour-measurements.md")
    a = p.parse_args()
    for tool in (a.forage, a.usage):
        if not os.access(os.path.join(ROOT, tool), os.X_OK):
            raise UserError(f"{tool}: not built (cmake --build --preset release)")
    write_text(os.path.join(ROOT, a.out), report(a.forage, a.usage))
    print(a.out)


if __name__ == "__main__":
    run_main(main)

#!/usr/bin/python3
"""The methodology study run again under the sensor lanes, against its runs before them: does
evolution under the new arithmetic reach the same level? First the chosen variant (`common`)
seed by seed, then every variant's finished runs.

    results/neatfa/method/sensor_lanes_check.py > results/neatfa/method/sensor-lanes-check.md

Each run of `runs/common-S` (the study's runs of the variant since the sensor lanes) was made by
    forage evolve neatfa --config results/neatfa/method/configs/common.toml --seed S \\
      --out results/neatfa/method/runs/common-S -j 2
and is compared with `a29e736/runs/common-S` (the same config and seed, made before the sensor
lanes); the other variants' runs come from `run.sh`, likewise beside `a29e736/runs/`.
"""
import os
import statistics
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(os.path.dirname(HERE)))  # results/
from method import VARIANTS, champion_scores, exact_mann_whitney  # noqa: E402
from script_support import FITNESS_PERCENT, read_csv  # noqa: E402

SEEDS = range(1, 6)


def unseen_score(run):
    """The champion's mean percent collected on the 20 environments no run saw."""
    return champion_scores(run)[0]


def finished_scores(runs_dir, variant):
    """The unseen scores of the variant's finished runs, by seed."""
    scores = (champion_scores(os.path.join(runs_dir, f"{variant}-{seed}")) for seed in SEEDS)
    return [s[0] for s in scores if s]


def mean_sd(scores):
    if len(scores) < 2:
        return "".join(f"{x:.1f} %" for x in scores)
    return f"{statistics.mean(scores):.1f} ± {statistics.stdev(scores):.1f} %"


def held_out_percent(run):
    """The champion's held-out score, as fitness percent."""
    last = read_csv(os.path.join(run, "generations.csv"))[-1]
    return float(last["champion_held_out"]) * FITNESS_PERCENT


def main():
    old, new = [], []
    print("# The methodology study under the sensor lanes\n")
    print("Made by `results/neatfa/method/sensor_lanes_check.py` (its docstring has the runs' "
          "commands). The `common` variant of `method.md` (6 robots, semi-clustered, 60 x 60 "
          "generations, common environments, held-out selection), seeds 1-5, under the sensor "
          "lanes (`runs/common-S`) and before them (`a29e736/runs/common-S`, the same config "
          "and seeds). Unseen score: the champion's percent collected on 20 environments that "
          "neither training nor selection saw.\n")
    print("| seed | unseen score, before | unseen score, sensor lanes "
          "| held-out fitness %, before | held-out fitness %, sensor lanes |")
    print("|---|---|---|---|---|")
    for seed in SEEDS:
        before = os.path.join(HERE, "a29e736", "runs", f"common-{seed}")
        after = os.path.join(HERE, "runs", f"common-{seed}")
        old.append(unseen_score(before))
        new.append(unseen_score(after))
        print(f"| {seed} | {old[-1]:.1f} % | {new[-1]:.1f} % | {held_out_percent(before):.1f} % "
              f"| {held_out_percent(after):.1f} % |")
    print(f"| mean ± sd | {mean_sd(old)} | {mean_sd(new)} | | |")
    u, p = exact_mann_whitney(new, old)
    print(f"\nMann-Whitney U (sensor lanes against before) = {u:g}, exact two-sided p = {p:.3f}.")
    print("\n## Every variant\n")
    print("Unseen score, mean ± sd over the finished runs (seeds 1-5 each). p: exact two-sided "
          "Mann-Whitney U of the runs under the sensor lanes against those before them. Both "
          "studies pooled: each variant's runs of both codes together (the arithmetic moves "
          "runs by less than they differ from one another), and p against the base's pooled "
          "runs.\n")
    print("| variant | runs before | score before | runs, sensor lanes | score, sensor lanes | p "
          "| both pooled | pooled p vs base |")
    print("|---|---|---|---|---|---|---|---|")
    pooled_base = None
    for variant in VARIANTS:
        before = finished_scores(os.path.join(HERE, "a29e736", "runs"), variant)
        after = finished_scores(os.path.join(HERE, "runs"), variant)
        p = f"{exact_mann_whitney(after, before)[1]:.3f}" if len(after) > 1 and before else ""
        pooled = before + after
        if variant == "base":
            pooled_base = pooled
        p_base = "" if variant == "base" or len(pooled) < 2 else \
            f"{exact_mann_whitney(pooled, pooled_base)[1]:.3f}"
        print(f"| {variant} | {len(before)} | {mean_sd(before)} | {len(after)} | {mean_sd(after)} "
              f"| {p} | {mean_sd(pooled)} | {p_base} |")


if __name__ == "__main__":
    main()

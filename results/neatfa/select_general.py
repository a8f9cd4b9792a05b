#!/usr/bin/python3
"""The general NeatFA controller is the best of several independent runs (restarts): each run
in results/neatfa/general/runs/seed-S, its champion chosen within the run on that run's
held-out environments. Runs of one configuration differ by more than configurations do
(results/neatfa/method/method.md), so one run is a lottery ticket. This scores each run's
champion on one validation set that no run trained or selected on (6 robots, every training
distribution, 20 trials each, master seed 777), copies the best one's champion.json, .dot,
generations.csv and champion-eval.csv to results/neatfa/general/, and writes selection.md.
What evaluates the general controller afterwards (compare, experiments 4-5) uses its own
environments again, so the reported numbers are not the ones it was picked on. The same
validation at a large swarm (--large, 30 robots) is reported beside it and not used in the
choice: it shows whether a run's champion keeps working in a crowd it never met. --no-choice
scores and reports the runs only, copying nothing: to compare configurations on the same
validation (results/neatfa/method/general/).

    results/neatfa/select_general.py [--forage PATH] [--general DIR] [--large N] [--no-choice]
"""
import argparse
import os
import shutil
import statistics
import sys
import tomllib

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from script_support import (FITNESS_PERCENT, ROOT, UserError, forage_json,  # noqa: E402
                            read_csv, run_main, write_text)

VALIDATION_SEED = 777
VALIDATION_TRIALS = 20
COPIED = ["champion.json", "champion.dot", "generations.csv", "champion-eval.csv"]


def settings(general):
    path = os.path.join(general, "config.toml")
    try:
        with open(path, "rb") as f:
            evolution = tomllib.load(f)["evolution"]
        return int(evolution["robots"]), list(evolution["distributions"])
    except (OSError, tomllib.TOMLDecodeError, KeyError, TypeError, ValueError) as e:
        raise UserError(f"{path}: no [evolution] robots and distributions ({e})")


def validate(forage, genome, robots, distribution):
    return forage_json([forage, "run", "-a", "neatfa", "--genome", genome, "-n", str(robots),
                        "-d", distribution, "-k", str(VALIDATION_TRIALS), "-s",
                        str(VALIDATION_SEED), "-j", "2", "--json"])["percent_collected_mean"]


def held_out(run):
    """The run's own held-out score of its champion, fitness percent (last generations.csv row)."""
    path = os.path.join(run, "generations.csv")
    last = read_csv(path)[-1]
    if "champion_held_out" not in last:
        raise UserError(f"{path}: no champion_held_out column (held-out selection off)")
    return float(last["champion_held_out"]) * FITNESS_PERCENT


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--forage", default="build/release/experiments/forage")
    p.add_argument("--general", default="results/neatfa/general")
    p.add_argument("--large", type=int, default=30, help="the large swarm reported (not chosen on)")
    p.add_argument("--no-choice", action="store_true", help="report the runs only, copy nothing")
    a = p.parse_args()
    if a.large < 1:
        raise UserError(f"--large: expected at least 1 robot, got {a.large}")
    general = os.path.join(ROOT, a.general)
    runs_dir = os.path.join(general, "runs")
    runs = sorted(d for d in os.listdir(runs_dir) if d.startswith("seed-")) \
        if os.path.isdir(runs_dir) else []
    finished = [r for r in runs if os.path.exists(os.path.join(runs_dir, r, "champion-eval.csv"))]
    if not finished:
        raise UserError(f"{runs_dir}: no finished run (seed-S folders with champion-eval.csv)")
    robots, distributions = settings(general)
    scores, large = {}, {}
    for r in finished:
        genome = os.path.join(a.general, "runs", r, "champion.json")
        scores[r] = [validate(a.forage, genome, robots, d) for d in distributions]
        large[r] = [validate(a.forage, genome, a.large, d) for d in distributions]
    best = max(finished, key=lambda r: statistics.mean(scores[r]))
    if a.no_choice:
        title, mark, outcome = "Runs of a general controller's configuration", "best", \
            "The best mean is marked; no controller is chosen (`--no-choice`)."
    else:
        for f in COPIED:
            shutil.copyfile(os.path.join(runs_dir, best, f), os.path.join(general, f))
        title, mark, outcome = "The general controller: the best of its runs", "chosen", \
            f"The best mean is the committed controller (`{a.general}/champion.json`)."
    lines = [f"# {title}", "",
             f"Made by `results/neatfa/select_general.py`. Each run: `forage evolve neatfa "
             f"--config {a.general}/config.toml --seed S --out {a.general}/runs/seed-S`. "
             f"Validation: {robots} robots, {VALIDATION_TRIALS} trials a distribution, master "
             f"seed {VALIDATION_SEED} (no run trained or selected on it); percent collected. "
             + outcome, "",
             "| run | own held-out score (fitness %) | " +
             " | ".join(f"validation: {d}" for d in distributions) + " | mean |",
             "|---|---|" + "---|" * len(distributions) + "---|"]
    for r in finished:
        label = f"{r} ({mark})" if r == best else r
        lines.append(f"| {label} | {held_out(os.path.join(runs_dir, r)):.1f} | " +
                     " | ".join(f"{s:.1f}" for s in scores[r]) +
                     f" | {statistics.mean(scores[r]):.1f} |")
    lines += ["", f"The same validation at {a.large} robots, reported and not used in the choice "
              "(the controller is trained and chosen at its training size):", "",
              "| run | " + " | ".join(f"{a.large} robots: {d}" for d in distributions) +
              " | mean |", "|---|" + "---|" * len(distributions) + "---|"]
    for r in finished:
        lines.append(f"| {r} | " + " | ".join(f"{s:.1f}" for s in large[r]) +
                     f" | {statistics.mean(large[r]):.1f} |")
    unfinished = [r for r in runs if r not in finished]
    if unfinished:
        lines += ["", f"Unfinished, not considered: {', '.join(unfinished)}."]
    write_text(os.path.join(general, "selection.md"), "\n".join(lines) + "\n")
    print(f"{a.general}/selection.md: {best}")


if __name__ == "__main__":
    run_main(main)

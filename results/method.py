#!/usr/bin/python3
"""The NeatFA methodology study (issue 21): which way of evolving converges best.

    python3 results/method.py results/neatfa/method [--out results/neatfa/method/method.md]

Reads DIR/runs/VARIANT-SEED/ (each a `forage evolve neatfa` folder, DIR/run.sh makes them)
and DIR/configs/VARIANT.toml. A run's score is its champion's percent collected on the 20
environments of champion-eval.csv, which neither training nor champion selection ever saw.
Per variant: the finished runs' mean, sd and best score, the exact two-sided Mann-Whitney
U test of its scores against the base variant's, and the winner's curse: the champion's score
as its run reported it (held-out, or the best training fitness) beside its score on the unseen
environments, both as fitness percent. Writes the report and, beside it,
learning-curves.png/.svg: per variant, the mean over runs of the training best per trial and,
where the champion is chosen on held-out environments, of the champion's held-out score.
"""
import itertools
import os
import statistics
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from script_support import (FITNESS_PERCENT, UserError, read_csv, report_main, run_main,  # noqa: E402
                            save_figure)

VARIANTS = ["base", "dense", "common", "fixed", "ten-trials", "no-held-out", "dense-common"]
WHAT = {
    "base": "fresh environments, 3 trials, held-out selection, minimal start",
    "dense": "the base, dense start (0-5 hidden nodes, every link)",
    "common": "the base, common environments per generation",
    "fixed": "the base, 3 environments fixed for the run",
    "ten-trials": "the base, 10 trials per genome",
    "no-held-out": "the base, champion = best training fitness",
    "dense-common": "the base, dense start and common environments",
}


def settings_of(path):
    """What the report needs of a configuration: the trial evaluations one generation costs
    (training, plus the champion candidates' held-out trials) and whether the environments are
    fixed."""
    try:
        with open(path, "rb") as f:
            config = tomllib.load(f)
        evolution = config["evolution"]
        per_generation = int(config["neat"]["population_size"]) * int(evolution["trials"]) + \
            int(evolution.get("champion_candidates", 0)) * int(evolution.get("held_out_trials", 0))
        return {"per_generation": per_generation, "trials": int(evolution["trials"]),
                "fixed": evolution.get("environments", "fresh") == "fixed"}
    except (tomllib.TOMLDecodeError, KeyError, TypeError, ValueError) as e:
        raise UserError(f"{path}: no [evolution] trials or [neat] population_size ({e})")


def champion_scores(run):
    """A finished run's champion on the unseen environments (champion-eval.csv): its mean
    percent collected (the run's score) and mean fitness percent; None if the run has not
    finished."""
    evaluation = os.path.join(run, "champion-eval.csv")
    if not os.path.exists(evaluation):
        return None
    evaluated = read_csv(evaluation)
    return (statistics.mean(float(r["percent_collected"]) for r in evaluated),
            statistics.mean(float(r["fitness_percent"]) for r in evaluated))


def read(directory):
    runs_dir = os.path.join(directory, "runs")
    if not os.path.isdir(runs_dir):
        raise UserError(f"{runs_dir}: no such folder (run {directory}/run.sh first)")
    variants = {}
    for variant in VARIANTS:
        config = os.path.join(directory, "configs", f"{variant}.toml")
        if not os.path.exists(config):
            raise UserError(f"{config}: no such file")
        settings = settings_of(config)
        runs = []
        for seed in range(1, 6):
            run = os.path.join(runs_dir, f"{variant}-{seed}")
            generations = os.path.join(run, "generations.csv")
            if not os.path.exists(generations):
                continue
            history = read_csv(generations)
            score, unseen = champion_scores(run) or (None, None)
            timing = read_csv(os.path.join(run, "timing.csv"))
            runs.append({"seed": seed, "history": history, "score": score, "unseen": unseen,
                         "seconds": float(timing[-1]["wall_seconds"]) if timing else 0.0})
        # Fixed environments' fitness is a sum over the trials; the others', a mean.
        per_trial = settings["trials"] if settings["fixed"] else 1
        variants[variant] = {"runs": runs, "per_trial": per_trial,
                          "per_generation": settings["per_generation"]}
    choice = os.path.join(directory, "choice.md")
    text = None
    if os.path.exists(choice):
        with open(choice) as f:
            text = f.read().strip()
    return {"variants": variants, "choice": text}


def reported(run, per_trial):
    """The champion's score as its run reported it, in fitness percent: its held-out score where
    the champion was chosen on held-out environments, else the best training fitness of the run
    (which is how that champion was chosen)."""
    last = run["history"][-1]
    if "champion_held_out" in last:
        return float(last["champion_held_out"]) * FITNESS_PERCENT
    return max(float(g["best"]) / per_trial for g in run["history"]) * FITNESS_PERCENT


def exact_mann_whitney(a, b):
    """Two-sided p of the U test by enumerating every split (ties count one half)."""
    def u_of(x, y):
        return sum((p > q) + 0.5 * (p == q) for p in x for q in y)
    u = u_of(a, b)
    pooled = a + b
    centre = len(a) * len(b) / 2
    extreme = 0
    splits = 0
    for chosen in itertools.combinations(range(len(pooled)), len(a)):
        x = [pooled[i] for i in chosen]
        y = [pooled[i] for i in range(len(pooled)) if i not in chosen]
        splits += 1
        extreme += abs(u_of(x, y) - centre) >= abs(u - centre) - 1e-12
    return u, extreme / splits


def report(study):
    variants = study["variants"]
    done = sum(1 for v in VARIANTS for r in variants[v]["runs"] if r["score"] is not None)
    lines = ["# NeatFA methodology study", "",
             "Generated by `results/method.py` from `runs/` (made by `run.sh` with the configs in "
             "`configs/`). 6 robots, semi-clustered, population 60 x 60 generations, 30-minute "
             "trials. A run's score: its champion's percent collected on 20 environments that "
             "neither training nor champion selection saw (`champion-eval.csv`). p: exact "
             "two-sided Mann-Whitney U against the base's scores. Reported -> unseen: the "
             "champion's score as its run reported it (held-out, or the best training fitness) "
             "and on the 20 unseen environments, fitness percent, mean over runs: the gap is the "
             "winner's curse.", "",
             f"Finished runs: {done} of {5 * len(VARIANTS)}.", "",
             "| variant | what | runs | score mean ± sd | best | p vs base | reported -> unseen "
             "| minutes per run |",
             "|---|---|---|---|---|---|---|---|"]
    base = [r["score"] for r in variants["base"]["runs"] if r["score"] is not None]
    for variant in VARIANTS:
        finished = [r for r in variants[variant]["runs"] if r["score"] is not None]
        scores = [r["score"] for r in finished]
        minutes = [r["seconds"] / 60 for r in finished]
        if scores:
            sd = statistics.stdev(scores) if len(scores) > 1 else 0.0
            p = "" if variant == "base" or len(base) < 2 or len(scores) < 2 else \
                f"{exact_mann_whitney(scores, base)[1]:.3f}"
            claimed = statistics.mean(reported(r, variants[variant]["per_trial"]) for r in finished)
            unseen = statistics.mean(r["unseen"] for r in finished)
            lines.append(f"| {variant} | {WHAT[variant]} | {len(scores)} | {statistics.mean(scores):.1f} "
                         f"± {sd:.1f} % | {max(scores):.1f} % | {p} | {claimed:.1f} -> {unseen:.1f} % "
                         f"| {statistics.mean(minutes):.1f} |")
        else:
            lines.append(f"| {variant} | {WHAT[variant]} | 0 | | | | | |")
    lines += ["", *equal_budget(variants)]
    # choice.md is written from the finished study's tables: beside a partial one it would
    # argue from numbers that are not there yet.
    if study["choice"] and done == 5 * len(VARIANTS):
        lines += ["", study["choice"]]
    elif study["choice"]:
        lines += ["", "The chosen method's reasoning (`choice.md`) is added when every run has "
                  "finished."]
    return "\n".join(lines)


def equal_budget(variants):
    """Each variant's champion at the base run's number of trial evaluations: its held-out
    score (fitness percent, mean over runs) at the last generation within that budget, so a
    costlier variant (more trials per genome) is compared at the same spend."""
    base = variants["base"]
    generations = min((len(r["history"]) for r in base["runs"] if r["score"] is not None),
                      default=0)
    budget = generations * base["per_generation"]
    lines = [f"At equal spend: the champion's held-out score after {budget:,} trial evaluations "
             f"(the base's {generations} generations), fitness percent, mean over runs.", "",
             "| variant | generations in that budget | runs | held-out score |", "|---|---|---|---|"]
    for variant in VARIANTS:
        within = budget // variants[variant]["per_generation"]
        runs = [r for r in variants[variant]["runs"] if within >= 1 and len(r["history"]) >= within]
        if not runs or "champion_held_out" not in runs[0]["history"][0]:
            continue
        held = statistics.mean(float(r["history"][within - 1]["champion_held_out"]) for r in runs)
        lines.append(f"| {variant} | {within} | {len(runs)} | {held * FITNESS_PERCENT:.1f} % |")
    return lines


def learning_curves(variants, out):
    fig, (train, held) = plt.subplots(1, 2, figsize=(11, 4))
    for variant in VARIANTS:
        runs = [r for r in variants[variant]["runs"] if r["history"]]
        if not runs:
            continue
        length = min(len(r["history"]) for r in runs)
        x = list(range(length))
        best = [statistics.mean(float(r["history"][g]["best"]) / variants[variant]["per_trial"]
                                for r in runs) for g in x]
        line, = train.plot(x, best, label=variant)
        if "champion_held_out" in runs[0]["history"][0]:
            held.plot(x, [statistics.mean(float(r["history"][g]["champion_held_out"]) for r in runs)
                          for g in x], label=variant, color=line.get_color())
    train.set(title="training: best genome's fitness per trial", xlabel="generation",
              ylabel="fitness (mean over runs)")
    held.set(title="champion's held-out fitness", xlabel="generation")
    for ax in (train, held):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    for ext in ("png", "svg"):
        save_figure(fig, os.path.join(out, f"learning-curves.{ext}"))
    plt.close(fig)


def read_and_plot(directory):
    study = read(directory)
    learning_curves(study["variants"], directory)
    return study


if __name__ == "__main__":
    run_main(lambda: report_main(__doc__, "method.md", read_and_plot, report))

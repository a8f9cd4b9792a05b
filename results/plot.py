#!/usr/bin/python3
"""Draws the paper's figures from experiment results (the CSVs alone).

    python3 results/plot.py DIR [DIR ...] [--out FOLDER]

Each DIR is an output folder of `forage experiment` or `forage compare` (it holds
summary.csv). Every figure that the given results allow is drawn, as PNG and SVG:
  figure6   percent of seeds collected against swarm size, semi-clustered
            (CPFA, DDSA, Levy, NeatFA evolved per size, the general NeatFA controller)
  figure7   NeatFA controllers evaluated on each distribution at swarm size 6
  figure8   the general NeatFA controller across swarm sizes, each distribution
  ablation  NeatFA with and without pheromone laying
  figure9   collected against each error model's level, 6 and 30 robots (experiment 4), with
            95 % confidence bands of the mean
  figure10  the committed controllers on conditions none was trained on (experiment 5)
Bars and points are means over trials; error bars one standard deviation. The measure is
seeds delivered to the nest / 256 (not the paper's fitness percent, which counts a seed still
carried at the end as a third).
"""
import argparse
import csv
import math
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:  # pragma: no cover - bootstrap installs python3-matplotlib
    sys.exit("plot.py: matplotlib is missing (scripts/bootstrap installs python3-matplotlib)")

from script_support import save_figure  # noqa: E402

DISTRIBUTIONS = ["random", "semi-clustered", "clustered"]
COLOURS = {"CPFA": "#7f7f7f", "DDSA": "#ff7f0e", "NeatFA": "#1f77b4",
           "NeatFA (general)": "#2ca02c", "Levy": "#9467bd", "random": "#1f77b4",
           "semi-clustered": "#ff7f0e", "clustered": "#7f7f7f"}


# How an algorithm's registry name appears in legends; any other name appears as it is.
DISPLAY_NAMES = {"cpfa": "CPFA", "ddsa": "DDSA", "levy": "Levy"}


def read_rows(dirs):
    rows = []
    for d in dirs:
        with open(os.path.join(d, "summary.csv"), newline="") as f:
            for r in csv.DictReader(f):
                r["robots"] = int(r["robots"])
                r["trained_robots"] = int(r["trained_robots"])
                r["n"] = int(r["n"])
                for k in ("percent_mean", "percent_std"):
                    r[k] = float(r[k])
                rows.append(r)
    return rows


def is_general(r):
    return r["algorithm"] == "neatfa" and "+" in r["trained_on"] or r["controller"].startswith("neatfa-general")


def series_of(r):
    if r["algorithm"] == "neatfa":
        return "NeatFA (general)" if is_general(r) else "NeatFA"
    return DISPLAY_NAMES.get(r["algorithm"], r["algorithm"])


def from_one_experiment(points):
    """points: {series: {experiment: {x: value}}} -> {series: {x: value}}, each series from the
    experiment giving it the most points: a curve is one experiment's (experiment 2 also
    evaluates a controller evolved on semi-clustered at 6 robots, which is not experiment 1's
    point at 6)."""
    return {name: max(by_experiment.values(), key=len) for name, by_experiment in points.items()}


def save(fig, out, name):
    os.makedirs(out, exist_ok=True)
    for ext in ("png", "svg"):
        save_figure(fig, os.path.join(out, f"{name}.{ext}"))
    plt.close(fig)
    print(os.path.join(out, name + ".png"))


def size_curve(ax, points, label, colour):
    """points: {robots: (mean, sd)}, drawn as a line with error bars."""
    pts = sorted(points.items())
    ax.errorbar([p[0] for p in pts], [p[1][0] for p in pts], yerr=[p[1][1] for p in pts],
                marker="o", capsize=3, label=label, color=colour)


def finish_size_axes(ax, title):
    ax.set_xlabel("swarm size (robots)")
    ax.set_ylabel("seeds collected (%)")
    ax.set_title(title)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend()


def figure6(rows, out):
    series = {}
    for r in rows:
        if r["evaluated_on"] != "semi-clustered" or r["label"] not in ("main", "sizes"):
            continue
        by_experiment = series.setdefault(series_of(r), {})
        by_experiment.setdefault(r["experiment"], {})[r["robots"]] = (r["percent_mean"], r["percent_std"])
    series = {k: v for k, v in from_one_experiment(series).items() if len(v) >= 2}
    if not series:
        return
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for name in ["CPFA", "DDSA", "NeatFA", "NeatFA (general)", "Levy"] + sorted(series):
        if name not in series:
            continue
        size_curve(ax, series.pop(name), name, COLOURS.get(name))
    finish_size_axes(ax, "Semi-clustered distribution: performance against swarm size")
    save(fig, out, "figure6")


def figure7(rows, out):
    bars = {}
    for r in rows:
        if r["algorithm"] != "neatfa" or r["robots"] != 6 or r["label"] not in ("main", "sizes", "distributions"):
            continue
        name = "general" if is_general(r) else r["trained_on"]
        by_experiment = bars.setdefault(name, {})
        by_experiment.setdefault(r["experiment"], {})[r["evaluated_on"]] = (r["percent_mean"], r["percent_std"])
    bars = {k: v for k, v in from_one_experiment(bars).items() if len(v) == 3}
    if not bars:
        return
    order = [n for n in DISTRIBUTIONS + ["general"] if n in bars]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    width = 0.8 / len(order)
    for i, name in enumerate(order):
        xs = [j + (i - (len(order) - 1) / 2) * width for j in range(3)]
        vals = [bars[name][d] for d in DISTRIBUTIONS]
        colour = COLOURS["NeatFA (general)"] if name == "general" else COLOURS.get(name)
        ax.bar(xs, [v[0] for v in vals], width, yerr=[v[1] for v in vals], capsize=3,
               label=f"evolved on {name}" if name != "general" else "general NeatFA", color=colour)
    ax.set_xticks(range(3), DISTRIBUTIONS)
    ax.set_xlabel("evaluated on")
    ax.set_ylabel("seeds collected (%)")
    ax.set_title("NeatFA at swarm size 6 across distributions")
    ax.legend()
    ax.grid(axis="y", alpha=0.3)
    save(fig, out, "figure7")


def figure8(rows, out):
    lines = {}
    for r in rows:
        if is_general(r) and r["label"] in ("main", "sizes", "distributions"):
            by_experiment = lines.setdefault(r["evaluated_on"], {})
            by_experiment.setdefault(r["experiment"], {})[r["robots"]] = (r["percent_mean"], r["percent_std"])
    lines = {k: v for k, v in from_one_experiment(lines).items() if len(v) >= 2}
    if not lines:
        return
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for d in DISTRIBUTIONS:
        if d in lines:
            size_curve(ax, lines[d], d, COLOURS[d])
    finish_size_axes(ax, "General NeatFA controller across swarm sizes")
    save(fig, out, "figure8")


def ablation(rows, out):
    pairs, order = {}, {}
    for r in rows:
        if r["algorithm"] != "neatfa":
            continue
        # Labels "no-pheromones", "with-pheromones" and "main" (with), each optionally prefixed
        # "SOURCE-" for the controllers of another experiment, which may share names with ours.
        label, source, kind = r["label"], r["experiment"], None
        for suffix, k in (("no-pheromones", "without"), ("with-pheromones", "with"), ("main", "with")):
            if label == suffix or label.endswith("-" + suffix):
                kind = k
                source = label[: -len(suffix) - 1] or source
        if kind is None:
            continue
        key = (f'{source}: {r["trained_on"]}, {r["trained_robots"]} robots\n'
               f'on {r["evaluated_on"]}, {r["robots"]}')
        pairs.setdefault(key, {})[kind] = (r["percent_mean"], r["percent_std"])
        order[key] = (source, r["trained_on"], r["trained_robots"], r["evaluated_on"], r["robots"])
    pairs = {k: v for k, v in pairs.items() if "with" in v and "without" in v}
    if not pairs:
        return
    keys = sorted(pairs, key=order.get)  # by source, then swarm size as a number
    fig, ax = plt.subplots(figsize=(max(6, 1.1 * len(keys)), 4.5))
    for i, kind in enumerate(["with", "without"]):
        xs = [j + (i - 0.5) * 0.4 for j in range(len(keys))]
        ax.bar(xs, [pairs[k][kind][0] for k in keys], 0.4, yerr=[pairs[k][kind][1] for k in keys],
               capsize=3, label=f"{kind} pheromone laying", color="#1f77b4" if kind == "with" else "#d62728")
    ax.set_xticks(range(len(keys)), keys, fontsize=7, rotation=30, ha="right")
    ax.set_ylabel("seeds collected (%)")
    ax.set_title("Pheromone ablation: NeatFA controllers re-evaluated without laying")
    ax.legend()
    ax.grid(axis="y", alpha=0.3)
    save(fig, out, "ablation")


# Experiment 4's error models: label "KEY-LEVEL" (or "none", every model's level 0) -> the
# panel's title, its x axis and the level as plotted.
ERROR_MODELS = {
    "position_noise_m": ("Localisation: position noise", "sd per reading (m)", float),
    "odometry_drift": ("Localisation: odometry drift", "drift (m per sqrt m driven)", float),
    "detection_miss": ("Detection", "probability of missing a seed per check", float),
    "wheel_noise": ("Actuators", "wheel speed noise (relative sd)", float),
    "sensor_noise": ("NeatFA's light and range sensors", "noise sd", float),
    "failure_mean_s": ("Robot failure", "failures per robot-hour", lambda v: 3600.0 / float(v)),
}
ERROR_SERIES = {"cpfa": ("CPFA", "#7f7f7f", "-"), "cpfa-retuned": ("CPFA re-tuned under noise", "#7f7f7f", "--"),
                "ddsa": ("DDSA", "#ff7f0e", "-"), "neatfa-general": ("NeatFA (general)", "#2ca02c", "-"),
                "levy": ("Levy", "#9467bd", "-")}


def error_level(label):
    """(model, level) of an experiment 4 label; ("none", 0) for the error-free runs; None else."""
    if label == "none":
        return "none", 0.0
    key, _, level = label.rpartition("-")
    if key in ERROR_MODELS:
        return key, ERROR_MODELS[key][2](level)
    return None


def error_points(rows):
    """Experiment 4's rows by (model, robots, controller) -> {level: row}; the error-free rows are
    level 0 of every model. Series of one point (a controller evaluated without errors alone)
    are left out."""
    points = {}
    for r in rows:
        level = error_level(r["label"])
        if level is None or r["controller"] not in ERROR_SERIES:
            continue
        for m in ERROR_MODELS if level[0] == "none" else [level[0]]:
            points.setdefault((m, r["robots"], r["controller"]), {})[level[1]] = r
    return {k: v for k, v in points.items() if len(v) >= 2}


def ci95(r):
    """Half width of the 95 % confidence interval of a summary row's mean percent."""
    return 1.96 * r["percent_std"] / math.sqrt(max(r["n"], 1))


def figure9(rows, out):
    points = error_points(rows)
    if not points:
        return
    models = list(ERROR_MODELS)
    sizes = {k[1] for k in points}
    sizes = sorted(sizes)
    fig, axes = plt.subplots(len(sizes), len(models), figsize=(3.2 * len(models), 3.0 * len(sizes)),
                             squeeze=False, sharey="row")
    for row, n in enumerate(sizes):
        for col, m in enumerate(models):
            ax = axes[row][col]
            for controller, (label, colour, style) in ERROR_SERIES.items():
                pts = sorted(points.get((m, n, controller), {}).items())
                if not pts:
                    continue
                xs = [p[0] for p in pts]
                mean = [p[1]["percent_mean"] for p in pts]
                half = [ci95(p[1]) for p in pts]
                ax.plot(xs, mean, style, marker="o", markersize=3, color=colour, label=label)
                ax.fill_between(xs, [a - h for a, h in zip(mean, half)], [a + h for a, h in zip(mean, half)],
                                color=colour, alpha=0.15)
            ax.set_title(f"{ERROR_MODELS[m][0]}, {n} robots", fontsize=8)
            ax.set_xlabel(ERROR_MODELS[m][1], fontsize=7)
            ax.tick_params(labelsize=7)
            ax.set_ylim(bottom=0)
            ax.grid(alpha=0.3)
            if col == 0:
                ax.set_ylabel("seeds collected (%)", fontsize=8)
    axes[0][0].legend(fontsize=6)
    fig.suptitle("Experiment 4: the committed controllers under error (semi-clustered)", fontsize=10)
    fig.tight_layout()
    save(fig, out, "figure9")


# Experiment 5's conditions, by label, in the figure's order.
GENERALISATION_LABELS = ["training", "poisson", "seeds", "arena-20m"]


def generalisation_points(rows):
    """Experiment 5's rows by (robots, label, distribution) -> {controller: row}."""
    points = {}
    for r in rows:
        if r["label"] in GENERALISATION_LABELS and r["controller"] in ERROR_SERIES:
            points.setdefault((r["robots"], r["label"], r["evaluated_on"]), {})[r["controller"]] = r
    return points


def figure10(rows, out):
    bars = {}  # robots -> {(label, distribution): {controller: row}}
    for (n, label, distribution), by_controller in generalisation_points(rows).items():
        bars.setdefault(n, {})[(label, distribution)] = by_controller
    if not bars:
        return
    sizes = sorted(bars)
    widths = [len(bars[n]) for n in sizes]
    fig, axes = plt.subplots(1, len(sizes), figsize=(sum(1.3 * w + 1 for w in widths), 4.5), squeeze=False,
                             gridspec_kw={"width_ratios": widths}, sharey=True)
    controllers = [c for c in ERROR_SERIES if c != "cpfa-retuned"]
    for ax, n in zip(axes[0], sizes):
        conditions = sorted(bars[n], key=lambda k: (GENERALISATION_LABELS.index(k[0]), k[1]))
        width = 0.8 / len(controllers)
        for i, c in enumerate(controllers):
            xs = [j + (i - (len(controllers) - 1) / 2) * width for j in range(len(conditions))]
            vals = [bars[n][k].get(c) for k in conditions]
            label, colour, _ = ERROR_SERIES[c]
            ax.bar(xs, [v["percent_mean"] if v else 0.0 for v in vals], width,
                   yerr=[ci95(v) if v else 0.0 for v in vals], capsize=2, color=colour, label=label)
        ax.set_xticks(range(len(conditions)), [k[1] for k in conditions], rotation=30, ha="right", fontsize=7)
        ax.set_title(f"{n} robots", fontsize=9)
        ax.grid(axis="y", alpha=0.3)
    axes[0][0].set_ylabel("seeds collected (%)")
    axes[0][0].legend(fontsize=7)
    fig.suptitle("Experiment 5: trained on 6 robots, evaluated where none was trained (95 % CI)", fontsize=10)
    fig.tight_layout()
    save(fig, out, "figure10")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("dirs", nargs="+")
    p.add_argument("--out")
    a = p.parse_args()
    rows = read_rows(a.dirs)
    out = a.out or os.path.join(a.dirs[0], "figures")
    for fn in (figure6, figure7, figure8, ablation, figure9, figure10):
        fn(rows, out)


if __name__ == "__main__":
    main()

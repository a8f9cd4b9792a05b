#!/usr/bin/python3
"""The paper's claims (SPEC 5, issue 21's goals) against experiments 1-3, computed from their CSVs.

Reads DIR/experiment1, DIR/experiment2 and DIR/experiment3 (summary.csv, statistics.csv, the
general controller's champion.json) and writes a markdown table: each claim, the paper's
number, ours with its 95 % interval or test, and a verdict by a stated rule. Comparisons across
two experiments (the general controller against experiment 1's CPFA, against experiment 2's
specific controllers) come from `forage stats A --against B`, so they are the suite's own
statistics. Percent collected throughout.

    results/claims.py [DIR] [--forage BIN] [--out FILE]   (DIR: results; FILE: DIR/claims.md)
"""
import argparse
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from script_support import (FITNESS_PERCENT, ROOT, UserError, read_csv, run_main,  # noqa: E402
                            run_tool, write_text)

SIZES = [2, 4, 6, 8, 10, 15, 20, 25, 30]
DISTRIBUTIONS = ["random", "semi-clustered", "clustered"]
GENERAL = "neatfa-general-random+semi-clustered+clustered-6"
ALPHA = 0.05
MISSING = "no such file (run the experiment first)"


class Summary:
    """One experiment's summary.csv: mean, sd and n of a controller where it was evaluated,
    and the 95 % interval of its mean from statistics.csv (the suite's Student's t)."""

    def __init__(self, folder):
        self.path = os.path.join(folder, "summary.csv")
        self.rows = {(r["label"], r["controller"], r["evaluated_on"], int(r["robots"])): r
                     for r in read_csv(self.path, MISSING)}
        self.intervals = {}
        self.pairs = read_csv(os.path.join(folder, "statistics.csv"), MISSING)
        for r in self.pairs:
            for side in ("a", "b"):
                key = (r["label"], r[f"controller_{side}"], r["evaluated_on"], int(r["robots"]))
                self.intervals[key] = (float(r[f"percent_ci95_low_{side}"]),
                                       float(r[f"percent_ci95_high_{side}"]))

    def get(self, controller, robots, evaluated_on="semi-clustered", label="main"):
        row = self.rows.get((label, controller, evaluated_on, robots))
        if row is None:
            raise UserError(f"{self.path}: no row for {controller} on {evaluated_on} at {robots} "
                            f"robots (label {label})")
        return float(row["percent_mean"]), float(row["percent_std"])

    def cell(self, controller, robots, evaluated_on="semi-clustered", label="main"):
        """'mean ± sd % [low, high]', and the interval."""
        mean, sd = self.get(controller, robots, evaluated_on, label)
        key = (label, controller, evaluated_on, robots)
        if key not in self.intervals:
            raise UserError(f"{self.path}: {controller} at {robots} robots is in no comparison "
                            f"of statistics.csv (no interval)")
        low, high = self.intervals[key]
        return f"{mean:.1f} ± {sd:.1f} % [{low:.1f}, {high:.1f}]", (low, high)

    def pair(self, a, b, robots, evaluated_on, label="main"):
        """The statistics.csv row of controllers a and b side by side, turned so that its
        difference is a's mean minus b's."""
        for r in self.pairs:
            if (r["label"], r["evaluated_on"], int(r["robots"])) != (label, evaluated_on, robots):
                continue
            if (r["controller_a"], r["controller_b"]) == (a, b):
                return r
            if (r["controller_a"], r["controller_b"]) == (b, a):
                return {**r, "percent_mean_a": r["percent_mean_b"],
                        "percent_mean_b": r["percent_mean_a"],
                        "difference": str(0.0 - float(r["difference"])),  # 0 - x: no -0
                        "difference_ci95_low": str(0.0 - float(r["difference_ci95_high"])),
                        "difference_ci95_high": str(0.0 - float(r["difference_ci95_low"]))}
        raise UserError(f"{self.path}: {a} and {b} on {evaluated_on} at {robots} robots are in no "
                        f"comparison of statistics.csv")

    def labelled(self, label):
        return [r for (lab, *_), r in self.rows.items() if lab == label]


def between(forage, a, b):
    """`forage stats A --against B`, the main evaluations' rows keyed by (evaluated_on, robots,
    controller_a, controller_b)."""
    with tempfile.TemporaryDirectory() as folder:
        out = os.path.join(folder, "between.csv")
        run_tool([forage, "stats", a, "--against", b, "--out", out])
        rows = read_csv(out)
    return {(r["evaluated_on"], int(r["robots"]), r["controller_a"], r["controller_b"]): r
            for r in rows if r["label"] == "main vs main"}


def versus_cell(r, rival=""):
    """'A against B % (rival): difference [95 %], Holm p' of a statistics row."""
    # statistics.csv writes p to 6 decimals, so a 0 there is below 1e-6, not nothing.
    p = float(r["p_holm"])
    return (f"{float(r['percent_mean_a']):.1f} against {float(r['percent_mean_b']):.1f} %"
            + (f" ({rival})" if rival else "") + ": "
            f"{float(r['difference']):+.1f} [{float(r['difference_ci95_low']):.1f}, "
            f"{float(r['difference_ci95_high']):.1f}], "
            + (f"Holm p = {p:.2g}" if p > 0 else "Holm p < 1e-6"))


def at_least(r):
    """A mean at least another's: met when it is higher, level when lower without a
    significant rank test, else not met."""
    if float(r["difference"]) >= 0:
        return "met"
    return "level (lower, not significantly)" if float(r["p_holm"]) >= ALPHA else "not met"


def linear_fit(xs, ys):
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
    syy = sum((y - my) ** 2 for y in ys)
    slope = sxy / sxx
    return slope, (sxy * sxy / (sxx * syy) if syy > 0 else 1.0)


def claims(root, forage):
    e1, e2, e3 = (Summary(os.path.join(root, f"experiment{k}")) for k in (1, 2, 3))
    rows = []

    def add(claim, paper, here, verdict, where):
        rows.append(f"| {claim} | {paper} | {here} | {verdict} | {where} |")

    neatfa = {n: e1.get(f"neatfa-semi-clustered-{n}", n) for n in SIZES}
    cpfa = {n: e1.get(f"cpfa-semi-clustered-{n}", n) for n in SIZES}
    ddsa = {n: e1.get("ddsa", n) for n in SIZES}
    at2, (low, high) = e1.cell("neatfa-semi-clustered-2", 2)
    add("NeatFA (exp. 1) at 2 robots", "9.7 %", at2,
        "met (9.7 inside the interval)" if low <= 9.7 <= high else
        f"above the paper's ({neatfa[2][0] - 9.7:+.1f} points)" if low > 9.7 else
        f"not met ({neatfa[2][0] - 9.7:+.1f} points)", "experiment1")
    add("NeatFA (exp. 1) at 30 robots (goal: at least 90 %)", "98.4 %",
        e1.cell("neatfa-semi-clustered-30", 30)[0],
        "met" if neatfa[30][0] >= 90 else f"not met ({90 - neatfa[30][0]:.1f} points short of 90)",
        "experiment1")
    for n, other, name, paper, goal in [(8, ddsa, "DDSA", 53.7, 50.0), (8, cpfa, "CPFA", 61.9, None),
                                        (30, cpfa, "CPFA", 103.2, None),
                                        (30, ddsa, "DDSA", 273.6, None)]:
        ratio = 100 * neatfa[n][0] / other[n][0] if other[n][0] > 0 else float("inf")
        if goal is not None:
            verdict = "met" if ratio >= goal else f"not met ({goal - ratio:.1f} points short of {goal:.0f} %)"
            claim = f"NeatFA / {name} at {n} robots (goal: at least half)"
        else:
            verdict = ("NeatFA ahead" if ratio >= 100 else
                       "comparable (within a factor of 2, the paper's criterion)" if ratio >= 50
                       else "not comparable (below half)")
            claim = f"NeatFA / {name} at {n} robots"
        add(claim, f"{paper} %", f"{ratio:.1f} % ({neatfa[n][0]:.1f} / {other[n][0]:.1f})",
            verdict, "experiment1")
    peak = max(SIZES, key=lambda n: ddsa[n][0])
    fall = ddsa[peak][0] - ddsa[30][0]
    add("DDSA falls off beyond 15 robots (nest crowding)", "yes",
        f"peak {ddsa[peak][0]:.1f} % at {peak} robots, {ddsa[30][0]:.1f} % at 30",
        "met" if peak <= 15 and fall > 0 else "not met", "experiment1")

    vs_cpfa = between(forage, os.path.join(root, "experiment3"), os.path.join(root, "experiment1"))
    for n in (20, 25, 30):
        r = vs_cpfa.get(("semi-clustered", n, GENERAL, f"cpfa-semi-clustered-{n}"))
        if r is None:
            raise UserError(f"experiment3 against experiment1: no comparison at {n} robots")
        add(f"general controller (exp. 3) at least CPFA (exp. 1, tuned per size) at {n} robots",
            "comparable", versus_cell(r), at_least(r), "experiment3, experiment1")

    for d in DISTRIBUTIONS:
        ys = [e3.get(GENERAL, n, d)[0] for n in SIZES]
        slope, r2 = linear_fit(SIZES, ys)
        add(f"general controller scales linearly ({d})", "linearly",
            f"{ys[0]:.1f} % at 2 to {ys[-1]:.1f} % at 30; {slope:.2f} points a robot, R² = {r2:.2f}",
            "met (R² ≥ 0.9, rising)" if r2 >= 0.9 and slope > 0 else
            ("rising, not linear (R² < 0.9)" if slope > 0 else "not met"), "experiment3")
    best = [n for n in SIZES
            if max(DISTRIBUTIONS, key=lambda d: e3.get(GENERAL, n, d)[0]) == "random"]
    add("general controller best on random, at every size", "yes",
        f"best on random at {len(best)} of {len(SIZES)} sizes"
        + ("" if len(best) == len(SIZES) else
           f" (not at {', '.join(str(n) for n in SIZES if n not in best)})"),
        "met" if len(best) == len(SIZES) else "not met", "experiment3")

    vs_specific = between(forage, os.path.join(root, "experiment3"), os.path.join(root, "experiment2"))
    for d in DISTRIBUTIONS:
        r = vs_specific.get((d, 6, GENERAL, f"neatfa-{d}-6"))
        if r is None:
            raise UserError(f"experiment3 against experiment2: no comparison on {d} at 6 robots")
        add(f"general controller meets or beats the one evolved on {d} (6 robots, on {d})", "yes",
            versus_cell(r), at_least(r), "experiment3, experiment2")

    for d in DISTRIBUTIONS:
        rival = max((f"neatfa-{o}-6" for o in DISTRIBUTIONS if o != "random"),
                    key=lambda c: e2.get(c, 6, d)[0])
        r = e2.pair("neatfa-random-6", rival, 6, d)
        add(f"the controller evolved on random is the best on {d} (exp. 2, 6 robots)", "yes",
            versus_cell(r, rival), at_least(r), "experiment2")

    kept = []
    for label, with_label in (("no-pheromones", "main"),
                              ("experiment1-no-pheromones", "experiment1-with-pheromones")):
        for r in e2.labelled(label):
            base = e2.get(r["controller"], int(r["robots"]), r["evaluated_on"], with_label)[0]
            if base > 0:
                kept.append(float(r["percent_mean"]) / base)
    collapsed = sum(1 for k in kept if k < 0.1)
    add("without pheromone laying NeatFA collapses to near zero (under a tenth of its "
        "collection)", "yes", f"{collapsed} of {len(kept)} controller-distribution pairs; "
        f"share kept {min(kept):.2f} to {max(kept):.2f}",
        "met" if collapsed == len(kept) else ("mostly" if collapsed * 2 > len(kept) else "not met"),
        "experiment2")

    champion = os.path.join(root, "experiment3", "controllers", GENERAL, "champion.json")
    if not os.path.exists(champion):
        raise UserError(f"{champion}: no such file")
    with open(champion) as f:
        genome = json.load(f)
    hidden = sum(1 for node in genome["nodes"] if node["type"] == "hidden")
    enabled = sum(1 for c in genome["connections"] if c.get("enabled", True))
    add("general controller's network", "50 nodes, 251 edges",
        f"{len(genome['nodes'])} nodes ({hidden} hidden), {enabled} enabled connections", "",
        "experiment3")
    return rows


def learning_rows(root):
    """Each NeatFA controller's champion, held-out fitness percent, at a quarter, half, three
    quarters and all of its generations, and what the last quarter added. The champion is the
    best held-out score so far, so the curve never falls; a last quarter that adds under a
    point says more of the same budget buys little."""
    rows = []
    for k in (1, 2, 3):
        folder = os.path.join(root, f"experiment{k}", "controllers")
        if not os.path.isdir(folder):
            continue
        names = sorted((n for n in os.listdir(folder) if n.startswith("neatfa")),
                       key=lambda n: [int(t) if t.isdigit() else t for t in n.split("-")])
        for name in names:
            path = os.path.join(folder, name, "generations.csv")
            history = read_csv(path) if os.path.exists(path) else []
            if not history or "champion_held_out" not in history[0]:
                continue  # not evolved here, or without held-out selection
            n = len(history)
            at = [float(history[max(0, round(n * q) - 1)]["champion_held_out"]) * FITNESS_PERCENT
                  for q in (0.25, 0.5, 0.75, 1.0)]
            gain = at[3] - at[2]
            rows.append(f"| experiment {k} | {name} | {n} | " + " | ".join(f"{v:.1f}" for v in at)
                        + f" | {gain:+.1f} | {'still rising' if gain >= 1.0 else 'flat'} |")
    return rows


def report(rows, learning):
    return "\n".join([
        "# The paper's claims against experiments 1-3", "",
        "Made by `results/claims.py` from the committed `summary.csv` files, and from `forage "
        "stats A --against B` where a claim compares two experiments (unpaired: they meet "
        "different environments). Percent collected, mean ± sd [95 % interval]. Verdicts: a "
        "\"goal\" is issue 21's; *at least* another mean is met when higher, *level* when lower "
        f"without a significant Holm-corrected Mann-Whitney test (p ≥ {ALPHA}), else not met.",
        "", "| claim | paper | here | verdict | from |", "|---|---|---|---|---|", *rows, "",
        "## Does more budget help?", "",
        "Each NeatFA controller's champion on its held-out environments (fitness percent, the "
        "`champion_held_out` column of its `generations.csv`) at a quarter, half, three quarters "
        "and all of its generations. The champion is the best held-out score so far, so the "
        "curve never falls; *flat*: the last quarter added under a point.", "",
        "| experiment | controller | generations | 1/4 | 1/2 | 3/4 | all | last quarter | |",
        "|---|---|---|---|---|---|---|---|---|", *learning]) + "\n"


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("dir", nargs="?", default=os.path.join(ROOT, "results"))
    p.add_argument("--forage", default="build/release/experiments/forage")
    p.add_argument("--out")
    a = p.parse_args()
    forage = a.forage if os.path.isabs(a.forage) else os.path.join(ROOT, a.forage)
    text = report(claims(a.dir, forage), learning_rows(a.dir))
    out = a.out or os.path.join(a.dir, "claims.md")

    write_text(out, text)
    print(out)


if __name__ == "__main__":
    run_main(main)

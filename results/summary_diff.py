#!/usr/bin/python3
"""Two runs of an experiment side by side: a markdown table of percent collected (mean ± sd)
for every row the two summary.csv files share, the first file's column first.

    results/summary_diff.py BEFORE.csv AFTER.csv [--before-label TEXT] [--after-label TEXT]

A row is matched on its label, controller, the distribution it was evaluated on and the swarm
size. To compare with a committed result: `git show COMMIT:results/experiment1/summary.csv >
before.csv`.
"""
import argparse
import csv
import os

from script_support import UserError, run_main

KEY = ("label", "controller", "evaluated_on", "robots")


def read_rows(path):
    if not os.path.isfile(path):
        raise UserError(f"{path}: no such file")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    needed = set(KEY) | {"percent_mean", "percent_std"}
    if not rows or not needed <= set(rows[0]):
        raise UserError(f"{path}: not a forage summary.csv (needs columns {', '.join(sorted(needed))})")
    return {tuple(r[k] for k in KEY): r for r in rows}


def cell(row):
    return f"{float(row['percent_mean']):.1f} ± {float(row['percent_std']):.1f}"


def table(before, after, before_label, after_label):
    lines = [f"| label | controller | evaluated on | robots | {before_label} | {after_label} |",
             "|---|---|---|---|---|---|"]
    for key, row in after.items():
        if key in before:
            lines.append(f"| {' | '.join(key)} | {cell(before[key])} | {cell(row)} |")
    return "\n".join(lines) + "\n"


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("before")
    p.add_argument("after")
    p.add_argument("--before-label", default="before")
    p.add_argument("--after-label", default="after")
    a = p.parse_args()
    print(table(read_rows(a.before), read_rows(a.after), a.before_label, a.after_label), end="")


if __name__ == "__main__":
    run_main(main)

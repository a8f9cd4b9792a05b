#!/usr/bin/python3
"""Runs of an experiment side by side: a markdown table of percent collected (mean ± sd), one
column per summary.csv in the order given, one row per row of the last file (a cell is empty
where an earlier file lacks that row).

    results/summary_diff.py OLDEST.csv [...] NEWEST.csv [--labels "A,B,..."]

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
    return f"{float(row['percent_mean']):.1f} ± {float(row['percent_std']):.1f}" if row else ""


def table(runs, labels):
    lines = [f"| label | controller | evaluated on | robots | {' | '.join(labels)} |",
             "|---|---|---|---|" + "---|" * len(runs)]
    for key in runs[-1]:
        lines.append(f"| {' | '.join(key)} | "
                     f"{' | '.join(cell(run.get(key)) for run in runs)} |")
    return "\n".join(lines) + "\n"


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("summaries", nargs="+", metavar="SUMMARY.csv")
    p.add_argument("--labels", help="the columns' headings, comma-separated (default: before, "
                                    "after for two files, else the file names)")
    a = p.parse_args()
    if len(a.summaries) < 2:
        raise UserError("give two summary.csv files at least")
    if a.labels is not None:
        labels = [s.strip() for s in a.labels.split(",")]
        if len(labels) != len(a.summaries):
            raise UserError(f"--labels: {len(labels)} labels for {len(a.summaries)} files")
    else:
        labels = ["before", "after"] if len(a.summaries) == 2 else a.summaries
    print(table([read_rows(s) for s in a.summaries], labels), end="")


if __name__ == "__main__":
    run_main(main)

#!/usr/bin/python3
"""The same NeatFA controllers evaluated by two builds of forage: what a change of the model's
arithmetic does to behaviour, apart from evolution's draw (a new evolution is another
controller). Each controller runs the same trials (master seed, so the same environments) under
both builds; the table gives each build's percent collected and the paired difference.

    results/same_controllers.py --old BIN --new BIN --at COMMIT --out OUT.md [--trials 40]
                                [--seed 5] GENOME:ROBOTS ...

GENOME is a path in the repository as it was at COMMIT (read with git show, so the controllers
stay those of that commit after a regeneration replaces them); ROBOTS the swarm size to run it at.
"""
import argparse
import math
import os
import subprocess
import tempfile

from script_support import ROOT, UserError, forage_json, run_main, write_text

Z95 = 1.96  # the paired differences' 95 % interval, normal approximation (40 trials: t 2.02)


def genome_at(commit, path, folder):
    done = subprocess.run(["git", "show", f"{commit}:{path}"], cwd=ROOT, capture_output=True,
                          text=True)
    if done.returncode != 0:
        raise UserError(f"{commit}:{path}: {done.stderr.strip()}")
    out = os.path.join(folder, path.replace("/", "_"))
    with open(out, "w") as f:
        f.write(done.stdout)
    return out


def percents(binary, genome, robots, trials, seed):
    d = forage_json([binary, "run", "-a", "neatfa", "--genome", genome, "-n", str(robots),
                     "-k", str(trials), "-s", str(seed), "-j", "2", "--json"])
    return [t["percent_collected"] for t in d["per_trial"]]


def mean_sd(xs):
    m = sum(xs) / len(xs)
    return m, math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1))


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--old", required=True, help="the forage binary before the change")
    p.add_argument("--new", required=True, help="the forage binary after it")
    p.add_argument("--at", required=True, help="the commit whose controllers to run")
    p.add_argument("--out", required=True, help="the table (markdown), written when complete")
    p.add_argument("--trials", type=int, default=40)
    p.add_argument("--seed", type=int, default=5)
    p.add_argument("controllers", nargs="+", metavar="GENOME:ROBOTS")
    a = p.parse_args()
    if a.trials < 2:
        raise UserError(f"--trials: {a.trials} is too few for a standard deviation (at least 2)")
    for b in (a.old, a.new):
        if not os.access(b, os.X_OK):
            raise UserError(f"{b}: not an executable")
    controllers = []  # (genome path, robots), every one checked before any trial runs
    for spec in a.controllers:
        path, _, robots = spec.rpartition(":")
        if not path or not robots.isdigit() or int(robots) < 1:
            raise UserError(f"{spec}: expected GENOME:ROBOTS with ROBOTS a positive count")
        controllers.append((path, int(robots)))
    lines = [f"Percent collected, semi-clustered, {a.trials} trials a row, master seed {a.seed}: the "
             f"controllers of {a.at} under the old and the new build; the difference is paired "
             f"(the same environments), with its 95 % interval.", "",
             "| controller | robots | old | new | new - old [95 %] |", "|---|---|---|---|---|"]
    with tempfile.TemporaryDirectory() as folder:
        for path, robots in controllers:
            genome = genome_at(a.at, path, folder)
            old = percents(a.old, genome, robots, a.trials, a.seed)
            new = percents(a.new, genome, robots, a.trials, a.seed)
            (mo, so), (mn, sn) = mean_sd(old), mean_sd(new)
            dm, ds = mean_sd([n - o for n, o in zip(new, old)])
            half = Z95 * ds / math.sqrt(a.trials)
            lines.append(f"| `{path}` | {robots} | {mo:.1f} ± {so:.1f} | {mn:.1f} ± {sn:.1f} | "
                         f"{dm:+.1f} [{dm - half:+.1f}, {dm + half:+.1f}] |")
    write_text(a.out, "\n".join(lines) + "\n")

if __name__ == "__main__":
    run_main(main)

#!/usr/bin/python3
"""How much each rule of the corrected SPEC (section 1-4) moves each algorithm: regenerates
results/fidelity.md (and fidelity.json, the raw numbers) from runs of the forage binary.

    results/fidelity.py [--forage PATH] [--trials N] [--threads N] [--out DIR]

Two studies, both on common environments (master seed 1, so every variant meets the same
layouts and start poses):
1. the rule table: the first SPEC's rules, each corrected rule alone on top of them, all of
   them together (the defaults), and all together under `rules = "originals"`; for CPFA (the
   published set), DDSA and the general NeatFA controller at 6 and 30 robots, semi-clustered
   and random;
2. the kinematic engine against Box2D (every algorithm, 6 and 30 robots, three distributions).
(DDSA against swarm size: scripts/ddsa_behaviour.py, results/ddsa/behaviour.md.)
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from script_support import (ROOT, UserError, forage_json, run_main,  # noqa: E402
                            write_atomically)

GENOME = "results/neatfa/general/champion.json"
PUBLISHED = "algorithms/cpfa/presets/published.toml"
ALGORITHMS = {  # name -> the settings that choose its committed controller
    "cpfa": ["--params", PUBLISHED],
    "ddsa": [],
    "neatfa": ["--genome", GENOME],
}

# The first SPEC's rules: world keys and per-algorithm settings (CPFA and DDSA only).
OLD_WORLD = {"contacts": '"shove"', "pheromone_reinforcement": "false",
             "pheromone_sense_radius_m": "0.10"}
OLD_SETTINGS = {"look": {"cpfa": "always", "ddsa": "always"},
                "return_to": {"cpfa": "rim", "ddsa": "rim"},
                "avoidance": {"cpfa": "nearest", "ddsa": "nearest"}}
# Each corrected rule: the world keys and settings it takes back from OLD_*, and which
# algorithms it can move at all (the others are left out of its row: identical by design).
RULES = [
    ("motor-held contacts", ["contacts"], [], ["cpfa", "ddsa", "neatfa"]),
    ("pickup only while looking", [], ["look"], ["cpfa", "ddsa"]),
    ("return to the nest centre", [], ["return_to"], ["cpfa", "ddsa"]),
    ("24-ray avoidance", [], ["avoidance"], ["cpfa", "ddsa"]),
    ("pheromone reinforcement, 0.09 m sensing",
     ["pheromone_reinforcement", "pheromone_sense_radius_m"], [], ["neatfa"]),
]
SIZES = [6, 30]
DISTRIBUTIONS = ["semi-clustered", "random"]


class Runner:
    def __init__(self, forage, trials, threads, scratch):
        self.forage, self.trials, self.threads, self.scratch = forage, trials, threads, scratch
        self.configs = 0

    def world_file(self, keys):
        self.configs += 1
        path = os.path.join(self.scratch, f"world{self.configs}.toml")
        with open(path, "w") as f:
            f.write("[world]\n" + "".join(f"{k} = {v}\n" for k, v in keys.items()))
        return path

    def run(self, algorithm, robots, distribution, world=None, settings=None, physics="kinematic"):
        cmd = [self.forage, "run", "--algorithm", algorithm, "--robots", str(robots),
               "--distribution", distribution, "--trials", str(self.trials), "--seed", "1",
               "--threads", str(self.threads), "--physics", physics, "--json"]
        cmd += ALGORITHMS.get(algorithm, [])
        if world:
            cmd += ["--config", self.world_file(world)]
        for k, v in (settings or {}).items():
            cmd += ["--set", f"{k}={v}"]
        j = forage_json(cmd)
        print(f"  {algorithm} x{robots} {distribution} {physics}: "
              f"{j['percent_collected_mean']:.1f} %", file=sys.stderr)
        return {"mean": j["percent_collected_mean"], "sd": j["percent_collected_std"]}


def variant(algorithm, taken_world=(), taken_settings=(), all_new=False):
    """World keys and settings of the first SPEC with the named rules taken back."""
    if all_new:
        return {}, {}
    world = {k: v for k, v in OLD_WORLD.items() if k not in taken_world}
    settings = {k: per[algorithm] for k, per in OLD_SETTINGS.items()
                if k not in taken_settings and algorithm in per}
    return world, settings


def rule_table(r):
    rows = []  # (label, {algorithm: {cell: result}})
    cells = [(n, d) for n in SIZES for d in DISTRIBUTIONS]

    def row(label, algorithms, make):
        print(label, file=sys.stderr)
        results = {}
        for a in algorithms:
            world, settings = make(a)
            results[a] = {f"{n} {d}": r.run(a, n, d, world, settings) for n, d in cells}
        rows.append((label, results))

    row("first SPEC", ALGORITHMS, lambda a: variant(a))
    for label, world_keys, setting_keys, moves in RULES:
        row(f"+ {label}", moves, lambda a, w=world_keys, s=setting_keys: variant(a, w, s))
    row("all corrected (equal rules, the default)", ALGORITHMS, lambda a: variant(a, all_new=True))
    row('all corrected, rules = "originals"', ALGORITHMS, lambda a: ({"rules": '"originals"'}, {}))
    return rows, [f"{n} {d}" for n, d in cells]


def engines(r):
    print("kinematic against box2d", file=sys.stderr)
    out = {}
    for a in ["random", "cpfa", "ddsa", "neatfa"]:
        for n in SIZES:
            for d in ["random", "semi-clustered", "clustered"]:
                out[f"{a} {n} {d}"] = {p: r.run(a, n, d, physics=p) for p in ["kinematic", "box2d"]}
    return out


def cell(x):
    return f"{x['mean']:.1f} ± {x['sd']:.1f}"


def markdown(rows, cells, eng, trials, commit):
    out = ["# Fidelity: how much each rule moves each algorithm", "",
           f"Regenerated by `results/fidelity.py` (commit {commit}; {trials} trials a cell, master "
           "seed 1, so every cell meets the same environments). Percent of the 256 seeds "
           "delivered, mean ± sd. *First SPEC*: the rules the suite ran before the second "
           "reading of the originals (robots shoving each other, pickup in every state, turning "
           "back at the nest rim, avoidance of the nearest obstacle, NeatFA pheromones never "
           "reinforced and sensed within 0.10 m). Each `+` row takes one corrected rule back "
           "alone; an algorithm a rule cannot move is left out of its row. CPFA runs the "
           "published set, NeatFA the committed general controller "
           f"(`{GENOME}`), DDSA its default plan.", ""]
    for a in ALGORITHMS:
        out += [f"## {a}", "", "| rules | " + " | ".join(cells) + " |",
                "|---|" + "---|" * len(cells)]
        base = rows[0][1][a]
        for label, results in rows:
            if a not in results:
                continue
            vals = []
            for c in cells:
                x = results[a][c]
                delta = x["mean"] - base[c]["mean"]
                vals.append(cell(x) + ("" if results is rows[0][1] else f" ({delta:+.1f})"))
            out.append(f"| {label} | " + " | ".join(vals) + " |")
        out.append("")
    out += ["## Kinematic engine against Box2D (corrected rules)", "",
            "| algorithm, robots, distribution | kinematic | box2d | relative difference |",
            "|---|---|---|---|"]
    for k, v in eng.items():
        kin, box = v["kinematic"]["mean"], v["box2d"]["mean"]
        rel = (kin - box) / box * 100 if box > 0 else float("nan")
        out.append(f"| {k} | {cell(v['kinematic'])} | {cell(v['box2d'])} | {rel:+.0f} % |")
    return "\n".join(out) + "\n"


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--forage", default=os.path.join(ROOT, "build/release/experiments/forage"))
    p.add_argument("--trials", type=int, default=20)
    p.add_argument("--threads", type=int, default=0)
    p.add_argument("--out", default=os.path.join(ROOT, "results"))
    a = p.parse_args()
    if not os.access(a.forage, os.X_OK):
        raise UserError(f"--forage: {a.forage} is not an executable (build with scripts/bootstrap)")
    if a.trials < 1:
        raise UserError(f"--trials: must be at least 1, got {a.trials}")
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True,
                            text=True).stdout.strip() or "unknown"
    with tempfile.TemporaryDirectory() as scratch:
        r = Runner(a.forage, a.trials, a.threads, scratch)
        rows, cells = rule_table(r)
        eng = engines(r)
    text = markdown(rows, cells, eng, a.trials, commit)
    raw = {"commit": commit, "trials": a.trials, "rules": rows, "engines": eng}

    def write_text(content):
        return lambda path: open(path, "w").write(content)

    write_atomically(os.path.join(a.out, "fidelity.md"), write_text(text))
    write_atomically(os.path.join(a.out, "fidelity.json"), write_text(json.dumps(raw, indent=1)))


if __name__ == "__main__":
    run_main(main)

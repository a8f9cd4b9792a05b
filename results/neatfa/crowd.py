#!/usr/bin/python3
"""Where the general NeatFA controller's robots stand still, and whether wheel noise frees them.

Runs `forage run --trace` for the committed general controller (semi-clustered, 6 and 30
robots, without and with wheel noise; one traced trial per master seed) and measures, from the
traces, how much of the robots' time they stand still (moved less than 5 cm in the last 10 s)
and where: within 1 m of the nest centre, against a wall, or elsewhere. Writes crowd.md.

    results/neatfa/crowd.py [--forage BIN] [--genome G.json] [--trials N] [--out FILE]
"""
import argparse
import math
import os
import statistics
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from plot_arena import read_trace  # noqa: E402
from script_support import ROOT, UserError, run_main, run_tool, write_text  # noqa: E402

SAMPLE_S = 10        # seconds between the trace's pose samples
STILL_M = 0.05       # moved less than this over one sample interval: standing still
NEST_ZONE_M = 1.0    # "at the nest": within this of the nest centre
WALL_GAP_M = 0.03    # "at a wall": the robot's edge within this of a wall
CASES = [(6, 0.0), (6, 0.4), (30, 0.0), (30, 0.4)]  # (robots, wheel noise)


def where_still(trace):
    """Shares of robot-samples standing still at the nest, at a wall and elsewhere."""
    h = trace["header"]
    half, radius = h["arena_half_m"], h["robot_radius_m"]
    nest = (h["nest"]["x_m"], h["nest"]["y_m"])
    counts = {"nest": 0, "wall": 0, "elsewhere": 0}
    total = 0
    for prev, pose in zip(trace["poses"], trace["poses"][1:]):
        for i in range(trace["robots"]):
            x, y = pose[3 * i] / 1000, pose[3 * i + 1] / 1000
            total += 1
            if math.hypot(x - prev[3 * i] / 1000, y - prev[3 * i + 1] / 1000) >= STILL_M:
                continue
            if math.hypot(x - nest[0], y - nest[1]) <= NEST_ZONE_M:
                counts["nest"] += 1
            elif half - max(abs(x), abs(y)) <= radius + WALL_GAP_M:
                counts["wall"] += 1
            else:
                counts["elsewhere"] += 1
    return {k: v / total for k, v in counts.items()}


def measure(forage, genome, robots, noise, seed, folder):
    """One traced trial: percent collected and where its robots stood still."""
    config = os.path.join(folder, f"world-{noise}.toml")
    with open(config, "w") as f:
        f.write(f"[world]\nwheel_noise = {noise}\n")
    trace_file = os.path.join(folder, f"trace-{robots}-{noise}-{seed}.jsonl")
    ticks = 16 * SAMPLE_S
    run_tool([forage, "run", "-a", "neatfa", "--genome", genome, "-d", "semi-clustered", "-n",
              str(robots), "-s", str(seed), "--config", config, "--trace", trace_file,
              "--trace-every", str(ticks)])
    trace = read_trace(trace_file)
    if trace["header"]["sample_every"] != ticks:
        raise UserError(f"{trace_file}: samples every {trace['header']['sample_every']} ticks")
    share = where_still(trace)
    share["percent"] = trace["end"]["percent_collected"]
    return share


def mean_sd(values):
    return statistics.mean(values), statistics.stdev(values) if len(values) > 1 else 0.0


def report(rows, genome, trials):
    out = ["# Where the general NeatFA controller's robots stand still", "",
           f"Made by `results/neatfa/crowd.py`: the controller `{genome}`, semi-clustered, "
           f"{trials} traced trials a row (`forage run -a neatfa --genome {genome} -n N -s S "
           f"--config WORLD --trace ...` for S = 1..{trials}). "
           f"A robot stands still when it moved less than {STILL_M * 100:.0f} cm in the last "
           f"{SAMPLE_S} s; *at the nest* is within {NEST_ZONE_M} m of its centre, *at a wall* its "
           f"edge within {WALL_GAP_M * 100:.0f} cm of one. Shares of all robot-time, mean ± sd "
           f"over the trials.", "",
           "| robots | wheel noise | percent collected | still at the nest | still at a wall | "
           "still elsewhere |", "|---|---|---|---|---|---|"]
    for (robots, noise), measured in rows:
        cells = [f"{m:.{d}f} ± {s:.{d}f}" for m, s, d in
                 [(*mean_sd([x["percent"] for x in measured]), 1)] +
                 [(*mean_sd([100 * x[k] for x in measured]), 0)
                  for k in ("nest", "wall", "elsewhere")]]
        out.append(f"| {robots} | {noise} | {cells[0]} | {cells[1]} % | {cells[2]} % | "
                   f"{cells[3]} % |")
    return "\n".join(out)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--forage", default="build/release/experiments/forage")
    p.add_argument("--genome", default="results/neatfa/general/champion.json")
    p.add_argument("--trials", type=int, default=5)
    p.add_argument("--out", default=os.path.join(ROOT, "results/neatfa/crowd.md"))
    a = p.parse_args()
    if a.trials < 1:
        raise UserError(f"--trials: expected at least 1, got {a.trials}")
    with tempfile.TemporaryDirectory() as folder:
        rows = [(case, [measure(a.forage, a.genome, *case, seed, folder)
                        for seed in range(1, a.trials + 1)]) for case in CASES]
    write_text(a.out, report(rows, a.genome, a.trials) + "\n")
    print(a.out)


if __name__ == "__main__":
    run_main(main)

#!/usr/bin/python3
"""Renders a forage trace (docs/trace-format.md) to a PNG overhead view like the paper's
Figures 1, 3, 4 and 5: walls, the nest and its light, seeds still on the ground and where
collected ones lay, every robot's path, the pheromones alive, and the robots.

    results/plot_arena.py TRACE OUT.png [--at SECONDS] [--paths SECONDS] [--title TEXT]

(#!/usr/bin/python3: matplotlib comes from Debian's python3-matplotlib.)
"""
import argparse
import gzip
import json
import math
import os
import sys
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from script_support import UserError, run_main, write_atomically  # noqa: E402

SEED = "#e0a020"
PHEROMONE = (0.67, 0.24, 0.78)
STATE_COLOURS = ["#2f7fc1", "#e4572e", "#2a9d5c", "#9b59b6", "#d4a017", "#17becf", "#8c564b",
                 "#e377c2", "#7f7f7f", "#bcbd22"]
NO_STATE_COLOUR = "#4a6fa5"


def trace_lines(path):
    """The lines of a trace, plain or gzip (recognised by its magic bytes)."""
    if not os.path.isfile(path):
        raise UserError(f"{path}: no such file")
    with open(path, "rb") as f:
        data = f.read()
    if data[:2] == b"\x1f\x8b":
        try:
            data = gzip.decompress(data)
        except (OSError, EOFError, zlib.error) as e:
            raise UserError(f"{path}: corrupt or truncated gzip data ({e})") from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        raise UserError(f"{path}: not UTF-8 text (not a forage trace?)") from None
    if not text:
        raise UserError(f"{path}: empty file (not a forage trace)")
    if not text.endswith("\n"):
        raise UserError(f"{path}: truncated (the file ends in the middle of a line)")
    return text[:-1].split("\n")


class Record:
    """One line, with typed field access whose errors name the file and line."""

    def __init__(self, path, number, line):
        self.where = f"{path}: line {number}"
        try:
            self.obj = json.loads(line)
        except ValueError:
            raise UserError(f"{self.where}: not JSON") from None
        if not isinstance(self.obj, dict):
            raise UserError(f"{self.where}: expected a JSON object")

    def get(self, key, kind):
        if key not in self.obj:
            raise UserError(f'{self.where}: missing "{key}"')
        value = self.obj[key]
        ok = {"int": lambda v: isinstance(v, int) and not isinstance(v, bool),
              "number": lambda v: isinstance(v, (int, float)) and not isinstance(v, bool)
              and math.isfinite(v),
              "str": lambda v: isinstance(v, str),
              "ints": lambda v: isinstance(v, list) and all(
                  isinstance(x, int) and not isinstance(x, bool) for x in v),
              "object": lambda v: isinstance(v, dict)}[kind]
        if not ok(value):
            raise UserError(f'{self.where}: "{key}": expected {kind}')
        return value


def read_trace(path):
    """The parts of a trace a picture needs, checked as they are read."""
    lines = trace_lines(path)
    head = Record(path, 1, lines[0])
    if head.obj.get("format") != "forage-trace":
        raise UserError(f'{head.where}: not a forage trace (expected "format": "forage-trace")')
    if head.get("version", "int") != 1:
        raise UserError(f"{head.where}: trace format version {head.obj['version']} is not supported")
    robots = head.get("robots", "int")
    seeds = head.get("seeds", "ints")
    t = {
        "header": head.obj, "robots": robots, "states": [],
        "seeds": [(seeds[i] / 1000, seeds[i + 1] / 1000) for i in range(0, len(seeds) - 1, 2)],
        "ticks": [], "poses": [], "state": [], "carrying": [], "pickup_tick": {}, "delivery_ticks": [], "laid": [],
        "expired_tick": {},
        "end": None,
    }
    for k in ("arena_half_m", "robot_radius_m", "seed_radius_m", "pheromone_decay_per_s"):
        head.get(k, "number")
    head.get("ticks_per_second", "int")
    nest = head.get("nest", "object")
    if not all(isinstance(nest.get(k), (int, float)) for k in ("x_m", "y_m", "radius_m")):
        raise UserError(f'{head.where}: "nest": expected x_m, y_m and radius_m')
    state = carrying = None
    for number, line in enumerate(lines[1:], start=2):
        r = Record(path, number, line)
        if t["end"] is not None:
            raise UserError(f'{r.where}: a record after the "end" record')
        kind = r.get("type", "str")
        if kind == "state":
            t["states"].append(r.get("name", "str"))
            continue
        tick = r.get("tick", "int")
        if kind == "sample":
            pose = r.get("pose", "ints")
            if len(pose) != 3 * robots:
                raise UserError(f'{r.where}: "pose": expected {3 * robots} values, got {len(pose)}')
            if "state" in r.obj:
                state = r.get("state", "ints")
            if "carrying" in r.obj:
                carrying = r.get("carrying", "ints")
            if carrying is None or len(carrying) != robots:
                raise UserError(f'{r.where}: "carrying": expected {robots} flags (required in the first sample)')
            t["carrying"].append(carrying)
            t["ticks"].append(tick)
            t["poses"].append(pose)
            t["state"].append(state)
        elif kind == "pickup":
            t["pickup_tick"][r.get("seed", "int")] = tick
        elif kind == "delivery":
            t["delivery_ticks"].append(tick)
        elif kind == "laid":
            first, birth, xy = r.get("first_serial", "int"), r.get("birth_tick", "int"), r.get("xy", "ints")
            for i in range(0, len(xy) - 1, 2):
                t["laid"].append((first + i // 2, tick, birth, xy[i] / 1000, xy[i + 1] / 1000))
        elif kind == "expired":
            first, count = r.get("first_serial", "int"), r.get("count", "int")
            for serial in range(first, first + count):
                t["expired_tick"][serial] = tick
        elif kind == "end":
            t["end"] = r.get("result", "object")
        elif kind != "second":
            raise UserError(f'{r.where}: unknown record type "{kind}"')
    if t["end"] is None:
        raise UserError(f'{path}: truncated after line {len(lines)}: no "end" record')
    if not t["ticks"]:
        raise UserError(f"{path}: no samples")
    return t


def plot(trace, out, at_s=None, paths_s=None, title=None, size_in=8.0, dpi=150):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection
    from matplotlib.patches import Circle, Rectangle

    h = trace["header"]
    tps = h["ticks_per_second"]
    last_tick = trace["ticks"][-1]
    tick = last_tick if at_s is None else min(last_tick, max(0, round(at_s * tps)))
    upto = sum(1 for x in trace["ticks"] if x <= tick)  # samples drawn
    first = 0 if paths_s is None else max(0, upto - 1 - round(paths_s * tps / h["sample_every"]))
    a, n = h["arena_half_m"], trace["robots"]

    fig, ax = plt.subplots(figsize=(size_in, size_in))
    ax.set_xlim(-a * 1.02, a * 1.02)
    ax.set_ylim(-a * 1.02, a * 1.02)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.add_patch(Rectangle((-a, -a), 2 * a, 2 * a, facecolor="#f4f1ea", edgecolor="#5b5f66", lw=3))
    nest = h["nest"]
    for k, alpha in ((4.0, 0.10), (2.5, 0.15), (1.6, 0.2)):  # the light's glow
        ax.add_patch(Circle((nest["x_m"], nest["y_m"]), nest["radius_m"] * k, color="#ffe678",
                            alpha=alpha, lw=0))
    # Above the paths (which all converge on it), below the robots.
    ax.add_patch(Circle((nest["x_m"], nest["y_m"]), nest["radius_m"], facecolor="#c8b49a",
                        edgecolor="#7a5c3a", lw=1.5, alpha=0.9, zorder=4.5))
    ax.plot([nest["x_m"]], [nest["y_m"]], marker="*", color="#ffd23f", markersize=12,
            markeredgecolor="#7a5c3a", zorder=4.6)

    # Pheromones alive at `tick`, their opacity their weight.
    decay = h["pheromone_decay_per_s"] / tps
    live = [(x, y, math.exp(-decay * (tick - birth))) for serial, laid, birth, x, y in trace["laid"]
            if laid <= tick and trace["expired_tick"].get(serial, math.inf) > tick]
    if live:
        ax.scatter([p[0] for p in live], [p[1] for p in live], s=4, lw=0, zorder=3,
                   color=[(*PHEROMONE, 0.15 + 0.75 * p[2]) for p in live])

    # Robot paths, one colour per robot.
    cmap = plt.get_cmap("tab20")
    poses = trace["poses"]
    for r in range(n):
        xy = [(p[3 * r] / 1000, p[3 * r + 1] / 1000) for p in poses[first:upto]]
        if len(xy) > 1:
            ax.add_collection(LineCollection([xy], colors=[cmap(r % 20)], linewidths=0.6,
                                             alpha=0.55, zorder=4))

    # Seeds: on the ground filled, collected ones as faint rings where they lay.
    seed_r = h["seed_radius_m"]
    ground = [s for i, s in enumerate(trace["seeds"]) if trace["pickup_tick"].get(i, math.inf) > tick]
    taken = [s for i, s in enumerate(trace["seeds"]) if trace["pickup_tick"].get(i, math.inf) <= tick]
    for x, y in taken:
        ax.add_patch(Circle((x, y), seed_r, fill=False, edgecolor="#a07828", alpha=0.4, lw=0.6,
                            zorder=5))
    for x, y in ground:
        ax.add_patch(Circle((x, y), seed_r, color=SEED, lw=0, zorder=5))

    # The robots at `tick`, coloured by state, with their heading.
    pose, state, carrying = poses[upto - 1], trace["state"][upto - 1], trace["carrying"][upto - 1]
    rr = h["robot_radius_m"]
    for r in range(n):
        x, y, th = pose[3 * r] / 1000, pose[3 * r + 1] / 1000, pose[3 * r + 2] / 1000
        s = state[r] if state else None
        named = s is not None and s < len(trace["states"]) and trace["states"][s]
        colour = STATE_COLOURS[s % len(STATE_COLOURS)] if named else NO_STATE_COLOUR
        ax.add_patch(Circle((x, y), rr, facecolor=colour, edgecolor="#1b1b1b", lw=0.8, zorder=6))
        ax.plot([x, x + rr * math.cos(th)], [y, y + rr * math.sin(th)], color="white", lw=1, zorder=7)
        if carrying[r]:
            ax.add_patch(Circle((x + 0.55 * rr * math.cos(th), y + 0.55 * rr * math.sin(th)),
                                0.8 * seed_r, facecolor=SEED, edgecolor="#1b1b1b", lw=0.5, zorder=8))
    handles = [Circle((0, 0), 1, color=STATE_COLOURS[i % len(STATE_COLOURS)], label=name)
               for i, name in enumerate(trace["states"]) if name]
    handles += [Circle((0, 0), 1, color=SEED, label=f"seeds on the ground ({len(ground)})")]
    if live:
        handles.append(Circle((0, 0), 1, color=PHEROMONE, label=f"pheromones ({len(live)})"))
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.08), ncol=len(handles),
              fontsize=8, frameon=False)

    collected = sum(1 for t in trace["delivery_ticks"] if t <= tick)
    total = len(trace["seeds"])
    seconds = tick / tps
    subtitle = (f"t = {int(seconds // 60)}:{seconds % 60:04.1f}, {collected} of {total} seeds "
                f"collected ({100 * collected / max(1, total):.1f} %)")
    ax.set_title(title or f"{h['algorithm']}, {h['distribution']}, {n} robots\n{subtitle}",
                 fontsize=11)
    fig.tight_layout()
    write_atomically(out, lambda temp: fig.savefig(temp, dpi=dpi, format="png"))
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description="Render a forage trace to a PNG overhead view.")
    parser.add_argument("trace", help="trace file (forage run --trace FILE), .jsonl or .jsonl.gz")
    parser.add_argument("out", help="the PNG to write")
    parser.add_argument("--at", type=float, metavar="SECONDS",
                        help="the moment to show (default: the end of the trial)")
    parser.add_argument("--paths", type=float, metavar="SECONDS",
                        help="draw only the last SECONDS of each path (default: all of it)")
    parser.add_argument("--title", help="replace the title")
    parser.add_argument("--size", type=float, default=8.0, help="figure size in inches (default 8)")
    parser.add_argument("--dpi", type=int, default=150, help="resolution (default 150)")
    args = parser.parse_args()
    for flag, value, lo in (("--at", args.at, 0), ("--paths", args.paths, 0), ("--size", args.size, 1)):
        if value is not None and not (math.isfinite(value) and value >= lo):
            raise UserError(f"{flag}: must be a number >= {lo}, got {value}")
    if not 10 <= args.dpi <= 1200:
        raise UserError(f"--dpi: must be between 10 and 1200, got {args.dpi}")
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        raise UserError("matplotlib is missing (apt-get install python3-matplotlib, and run "
                        "this script with /usr/bin/python3)") from None
    plot(read_trace(args.trace), args.out, args.at, args.paths, args.title, args.size, args.dpi)


if __name__ == "__main__":
    run_main(main)

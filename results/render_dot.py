#!/usr/bin/python3
"""Renders a Graphviz DOT file (a NeatFA network, say) to a PNG with Debian's graphviz.

    results/render_dot.py NET.dot OUT.png [--dpi 150]

As a library: render_dot(dot_path, png_path, dpi=150).
"""
import argparse
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from script_support import UserError, run_main, write_atomically  # noqa: E402


def render_dot(dot_path, png_path, dpi=150):
    if not os.path.isfile(dot_path):
        raise UserError(f"{dot_path}: no such file")
    dot = shutil.which("dot")
    if dot is None:
        raise UserError("graphviz's 'dot' is not installed (apt-get install graphviz)")

    def write(temp):
        done = subprocess.run([dot, "-Tpng", f"-Gdpi={dpi}", "-o", temp, dot_path],
                              capture_output=True, text=True)
        if done.returncode != 0:
            first = (done.stderr.strip().splitlines() or ["dot failed"])[0]
            first = first.removeprefix("Error: ")  # dot's messages name the file already
            raise UserError(first if first.startswith(dot_path) else f"{dot_path}: {first}")

    write_atomically(png_path, write)


def main():
    parser = argparse.ArgumentParser(description="Render a Graphviz DOT file to PNG.")
    parser.add_argument("dot", help="the DOT file")
    parser.add_argument("out", help="the PNG to write")
    parser.add_argument("--dpi", type=int, default=150, help="resolution (default 150)")
    args = parser.parse_args()
    if not 10 <= args.dpi <= 1200:
        raise UserError(f"--dpi: must be between 10 and 1200, got {args.dpi}")
    render_dot(args.dot, args.out, args.dpi)


if __name__ == "__main__":
    run_main(main)

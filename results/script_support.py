"""What the scripts in results/ share: errors in the project's format and atomic output."""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))  # the checkout
FITNESS_PERCENT = 100 / 3 / 256  # fitness (3 a delivery, 1 a seed held) per trial -> percent


class UserError(Exception):
    """Bad input (a file, a flag): printed as one 'error:' line, exit status 2."""


def run_main(main):
    """Calls main(); a UserError becomes `NAME: error: ...` on stderr and exit status 2."""
    name = os.path.basename(sys.argv[0])
    try:
        main()
    except UserError as e:
        print(f"{name}: error: {e}", file=sys.stderr)
        sys.exit(2)


def run_tool(cmd):
    """Runs one of the project's binaries from the checkout's root: its standard output, or a
    UserError naming the command with its stderr."""
    done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    if done.returncode != 0:
        raise UserError(f"{' '.join(cmd)}: {done.stderr.strip()}")
    return done.stdout


def forage_json(cmd):
    """A `forage ... --json` command's output, parsed."""
    return json.loads(run_tool(cmd))


def read_csv(path, missing="no such file"):
    """A CSV file's rows as dicts; a missing file is a UserError naming it (and `missing`)."""
    if not os.path.exists(path):
        raise UserError(f"{path}: {missing}")
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def write_text(path, text):
    """Writes `text` to `path` atomically (write_atomically)."""
    def write(temp):
        with open(temp, "w") as f:
            f.write(text)
    write_atomically(path, write)


def write_atomically(path, write):
    """Calls write(temp_path) on a temporary file beside `path`, then renames it over `path`:
    a picture under the real name is always complete."""
    directory = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(directory):
        raise UserError(f"{path}: no such directory: {directory}")
    suffix = os.path.splitext(path)[1]
    fd, temp = tempfile.mkstemp(dir=directory, prefix=f".{os.path.basename(path)}.", suffix=suffix)
    os.close(fd)
    try:
        write(temp)
        os.chmod(temp, 0o644)
        os.replace(temp, path)
    except BaseException:
        if os.path.exists(temp):
            os.unlink(temp)
        raise



def save_figure(fig, path, dpi=150):
    """Saves a matplotlib figure atomically (its format from the name), the same bytes for the
    same figure: an SVG without its date and with fixed element ids."""
    import matplotlib
    matplotlib.rcParams["svg.hashsalt"] = "forage"
    fmt = os.path.splitext(path)[1][1:]
    metadata = {"Date": None} if fmt == "svg" else {}
    write_atomically(path, lambda temp: fig.savefig(temp, format=fmt, dpi=dpi, bbox_inches="tight",
                                                    metadata=metadata))


def report_main(doc, default_name, read, report):
    """The command line of a report script, `SCRIPT DIR [--out FILE]`: read(DIR) gives what
    report() turns into markdown, written atomically to FILE (default DIR/default_name)."""
    p = argparse.ArgumentParser(description=doc.splitlines()[0])
    p.add_argument("dir")
    p.add_argument("--out")
    a = p.parse_args()
    out = a.out or os.path.join(a.dir, default_name)
    write_text(out, report(read(a.dir)) + "\n")
    print(out)

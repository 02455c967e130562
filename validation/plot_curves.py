#!/usr/bin/python3
"""Line/marker plot of CSV columns, one PNG (Debian's python3-matplotlib).

usage: plot_curves.py out.png --curve FILE:XCOL:YCOL:LABEL[:STYLE] [--curve ...]
                      [--title T] [--xlabel X] [--ylabel Y] [--logy]
STYLE is a matplotlib format string ("k-", "o", "r--"); default: markers.
"""
import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def literal(text):
    """A title as given (e.g. a deck's): '$' is a dollar, not mathtext."""
    return text.replace("$", r"\$")


def column(path, name):
    try:
        with open(path, newline="") as handle:
            rows = list(csv.DictReader(handle))
    except OSError as err:
        sys.exit("plot_curves: cannot read %s: %s" % (path, err))
    if not rows or name not in rows[0]:
        sys.exit("plot_curves: %s has no column '%s'" % (path, name))
    return [float(r[name]) for r in rows]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("output")
    parser.add_argument("--curve", action="append", required=True)
    parser.add_argument("--title", default="")
    parser.add_argument("--xlabel", default="")
    parser.add_argument("--ylabel", default="")
    parser.add_argument("--logy", action="store_true")
    args = parser.parse_args()
    fig, ax = plt.subplots(figsize=(7, 4.5), constrained_layout=True)
    for spec in args.curve:
        parts = spec.split(":")
        if len(parts) < 4:
            sys.exit("plot_curves: --curve wants FILE:XCOL:YCOL:LABEL[:STYLE], got " + spec)
        path, xcol, ycol, label = parts[:4]
        style = parts[4] if len(parts) > 4 else "o"
        kwargs = {"ms": 2.5} if "o" in style or "." in style else {"lw": 1.4}
        ax.plot(column(path, xcol), column(path, ycol), style, label=label, **kwargs)
    if args.logy:
        ax.set_yscale("log")
    ax.set_title(literal(args.title))
    ax.set_xlabel(args.xlabel)
    ax.set_ylabel(args.ylabel)
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small")
    fig.savefig(args.output, dpi=130)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Particles of a CSV (columns x, y and a colour column) as a PNG picture.

usage: plot_particles.py in.csv out.png --color COLUMN [--title T] [--xlim a b] [--ylim a b]
                         [--scale 1e3 --unit mm] [--categorical]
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


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("input")
    parser.add_argument("output")
    parser.add_argument("--color", required=True)
    parser.add_argument("--title", default="")
    parser.add_argument("--xlim", nargs=2, type=float)
    parser.add_argument("--ylim", nargs=2, type=float)
    parser.add_argument("--scale", type=float, default=1.0, help="multiply coordinates by this")
    parser.add_argument("--unit", default="")
    parser.add_argument("--categorical", action="store_true", help="colour by category (e.g. material)")
    parser.add_argument("--size", type=float, default=0.6)
    args = parser.parse_args()
    try:
        with open(args.input, newline="") as handle:
            rows = list(csv.DictReader(handle))
    except OSError as err:
        sys.exit("plot_particles: cannot read %s: %s" % (args.input, err))
    if not rows or any(c not in rows[0] for c in ("x", "y", args.color)):
        sys.exit("plot_particles: %s needs columns x, y, %s" % (args.input, args.color))
    x = [float(r["x"]) * args.scale for r in rows]
    y = [float(r["y"]) * args.scale for r in rows]
    c = [float(r[args.color]) for r in rows]
    fig, ax = plt.subplots(figsize=(7, 6), constrained_layout=True)
    cmap = "coolwarm" if args.categorical else "viridis"
    sc = ax.scatter(x, y, s=args.size, c=c, cmap=cmap, linewidths=0)
    if not args.categorical:
        fig.colorbar(sc, ax=ax, label=args.color)
    ax.set_aspect("equal")
    if args.xlim:
        ax.set_xlim(*args.xlim)
    if args.ylim:
        ax.set_ylim(*args.ylim)
    unit = " [%s]" % args.unit if args.unit else ""
    ax.set_xlabel("x" + unit)
    ax.set_ylabel("y" + unit)
    ax.set_title(literal(args.title))
    fig.savefig(args.output, dpi=130)


if __name__ == "__main__":
    main()

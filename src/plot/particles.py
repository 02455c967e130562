#!/usr/bin/python3
"""Particles of a CSV (columns x, y[, z] and a colour column) as a PNG picture.

The one script for particle pictures: `sph plot` (src/plot_run.cpp) and the validation
reports (validation/plot.hpp: plot_particles) draw with it.

usage: particles.py in.csv out.png --color COLUMN [--color-label L] [--color-unit SI_UNIT]
                    [--categorical [--names NAME ...]] [--failed COLUMN] [--dimension 1|2|3]
                    [--title T] [--xlim a b] [--ylim a b] [--scale 1e3 --unit mm]
                    [--size auto|AREA] [--metadata KEY=VALUE ...]

2D: a scatter of the particles, aspect equal, colour bar with the field's unit (shown in a
readable multiple: GPa, km/s, mm, MJ/kg, g/cm3), or for --categorical a legend naming each
value (--names: the name of 0, 1, ...). 1D: the field against x. 3D: the projection along z
onto the x-y plane, nearer particles (larger z) drawn on top, with a note saying so.
--size auto (the default) makes a marker 1.45 particle spacings wide in the picture when the CSV
has a column `spacing` (in the coordinates' unit before --scale), else 0.6 pt^2. A 2D or 3D
picture is 8 in (1200 px) wide and as tall as the particles' box needs (300 to 1200 px); 1D
is 1200 x 900.
Particles whose --failed column is not 0 are drawn as 'x' in their colour (legend: how many).
The PNG carries text chunks for its tests: Title, sph:field, sph:legend (the category names),
sph:colorbar (the colour bar's pixel box x0 y0 x1 y1, from the top left), sph:particles,
sph:failed, sph:note (3D), and each --metadata KEY=VALUE.
"""
import argparse
import csv
import math
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

# SI unit -> (shown unit, factor) by the largest magnitude of the values: the readable multiple.
READABLE = {
    "Pa": [(1e9, "GPa", 1e-9), (1e6, "MPa", 1e-6), (1e3, "kPa", 1e-3)],
    "m/s": [(1e3, "km/s", 1e-3)],
    "m": [(0.0, "mm", 1e3)],
    "J/kg": [(1e6, "MJ/kg", 1e-6), (1e3, "kJ/kg", 1e-3)],
    "kg/m^3": [(100.0, "g/cm\u00b3", 1e-3)],
    "kg/m3": [(100.0, "g/cm\u00b3", 1e-3)],
}


def literal(text):
    """A title as given (e.g. a deck's): '$' is a dollar, not mathtext."""
    return text.replace("$", r"\$")


def superscripts(unit):
    """kg/m^3 and kg/m3 as kg/m\u00b3 (outside mathtext matplotlib draws '^' as it is)."""
    return re.sub(r"(?<=[A-Za-z])\^?([23])(?![0-9])", lambda m: "\u00b2" if m.group(1) == "2" else "\u00b3", unit)


def readable(unit, values):
    """The unit to show `values` (SI, in `unit`) in, and the factor to it."""
    finite = values[np.isfinite(values)]
    largest = float(np.max(np.abs(finite))) if finite.size else 0.0
    for above, shown, factor in READABLE.get(unit, []):
        if largest >= above:
            return shown, factor
    return superscripts(unit), 1.0


def read_columns(path, needed):
    try:
        with open(path, newline="") as handle:
            rows = list(csv.DictReader(handle))
    except OSError as err:
        sys.exit("particles.py: cannot read %s: %s" % (path, err))
    if not rows or any(c not in rows[0] for c in needed):
        sys.exit("particles.py: %s needs columns %s" % (path, ", ".join(needed)))
    return {name: np.array([float(r[name]) for r in rows]) for name in rows[0]}


def marker_area(ax, fig, spacing, scale):
    """Marker area [pt^2] of a disc 1.45 median particle spacings wide in the picture: the
    discs of a square lattice then cover its cells (> sqrt 2), with no white seams."""
    fig.canvas.draw()  # the final layout, so transData is the saved picture's
    x0 = ax.transData.transform((0.0, 0.0))[0]
    x1 = ax.transData.transform((float(np.median(spacing)) * scale, 0.0))[0]
    width_points = 1.45 * abs(x1 - x0) * 72.0 / fig.dpi
    return max(width_points, 0.3) ** 2


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("input")
    parser.add_argument("output")
    parser.add_argument("--color", required=True, help="the column to colour by")
    parser.add_argument("--color-label", help="its name on the colour bar (default: the column)")
    parser.add_argument("--color-unit", default="", help="its SI unit")
    parser.add_argument("--categorical", action="store_true", help="colour by category (e.g. material)")
    parser.add_argument("--names", nargs="*", default=[], help="the category names of 0, 1, ...")
    parser.add_argument("--failed", help="a column, not 0 for failed particles")
    parser.add_argument("--dimension", type=int, choices=(1, 2, 3), default=2)
    parser.add_argument("--title", default="")
    parser.add_argument("--xlim", nargs=2, type=float)
    parser.add_argument("--ylim", nargs=2, type=float)
    parser.add_argument("--scale", type=float, default=1.0, help="multiply coordinates by this")
    parser.add_argument("--unit", default="", help="the coordinates' unit after --scale")
    parser.add_argument("--size", default="auto", help="marker area in pt^2, or auto")
    parser.add_argument("--metadata", action="append", default=[], help="KEY=VALUE, a PNG text chunk")
    args = parser.parse_args()

    needed = ["x", args.color] + ([] if args.dimension == 1 else ["y"]) + ([args.failed] if args.failed else [])
    columns = read_columns(args.input, needed)
    x = columns["x"] * args.scale
    y = columns["y"] * args.scale if "y" in columns else np.zeros_like(x)
    c = columns[args.color]
    failed = columns[args.failed] != 0 if args.failed else np.zeros(x.shape, dtype=bool)
    if args.dimension == 3:  # far first, so the near particles are drawn over them
        order = np.argsort(columns["z"], kind="stable")
        x, y, c, failed = x[order], y[order], c[order], failed[order]
    label = args.color_label or args.color
    shown_unit, factor = ("", 1.0) if args.categorical else readable(args.color_unit, c)
    c = c * factor
    axis_unit = " [%s]" % args.unit if args.unit else ""
    value_label = label + (" [%s]" % shown_unit if shown_unit else "")

    if args.dimension == 1:
        fig, ax = plt.subplots(figsize=(8, 6), dpi=150, layout="constrained")
    else:  # the figure as tall as the particles' box needs at 8 in wide (2 to 8 in): no empty bands
        span_x = (x.min(), x.max()) if len(x) else (0.0, 1.0)
        span_y = (y.min(), y.max()) if len(y) else (0.0, 1.0)
        pad = 0.02 * max(span_x[1] - span_x[0], span_y[1] - span_y[0], 1e-30)
        xlim = args.xlim or (span_x[0] - pad, span_x[1] + pad)
        ylim = args.ylim or (span_y[0] - pad, span_y[1] + pad)
        left, right = 0.1, (0.97 if args.categorical else 0.84)  # of the width; right of it: the colour bar
        below, above = 0.6, (0.75 if args.dimension == 3 else 0.5)  # inches: the x label; the title (and note)
        height = (right - left) * 8.0 * (ylim[1] - ylim[0]) / (xlim[1] - xlim[0]) + below + above
        height = min(8.0, max(2.0, height))
        fig = plt.figure(figsize=(8, height), dpi=150)
        ax = fig.add_axes([left, below / height, right - left, 1.0 - (below + above) / height])
    metadata = {"Title": args.title, "sph:field": value_label, "sph:particles": str(len(x)), "sph:failed": str(int(failed.sum()))}
    handles = []
    categories = sorted(set(c.tolist())) if args.categorical else []

    def name_of(value):
        k = int(round(value))
        return args.names[k] if 0 <= k < len(args.names) and k == value else "%s %g" % (label, value)

    if args.categorical:
        palette = plt.get_cmap("tab10")
        colours = {v: palette(k % 10) for k, v in enumerate(categories)}
        rgba = np.array([colours[v] for v in c.tolist()]) if len(c) else np.zeros((0, 4))
        handles = [Line2D([], [], linestyle="", marker="o", color=colours[v], label=name_of(v)) for v in categories]
        metadata["sph:legend"] = "; ".join(name_of(v) for v in categories)

    if args.dimension == 1:
        if args.categorical:
            ax.scatter(x, c, s=12, c=rgba, linewidths=0)
            ax.set_yticks(categories, [name_of(v) for v in categories])
        else:
            ax.plot(x, c, "-", color="0.6", linewidth=0.8)
            ax.scatter(x[~failed], c[~failed], s=6, color="C0", linewidths=0)
            ax.set_ylabel(value_label)
        if failed.any():
            ax.scatter(x[failed], c[failed], s=20, marker="x", color="k", linewidths=0.8)
        ax.set_xlabel("x" + axis_unit)
        ax.grid(alpha=0.3)
    else:
        ax.set_aspect("equal")
        ax.set_xlim(*xlim)
        ax.set_ylim(*ylim)
        ax.set_xlabel("x" + axis_unit)
        ax.set_ylabel("y" + axis_unit)
        colour = {"c": rgba} if args.categorical else {"c": c, "cmap": "viridis"}
        finite = c[np.isfinite(c)]
        limits = {} if args.categorical or not finite.size else {"vmin": finite.min(), "vmax": finite.max()}
        intact = ax.scatter(x[~failed], y[~failed], s=0.6, linewidths=0,
                            **{k: (v[~failed] if k == "c" else v) for k, v in colour.items()}, **limits)
        broken = ax.scatter(x[failed], y[failed], s=0.6, marker="x", linewidths=0.5,
                            **{k: (v[failed] if k == "c" else v) for k, v in colour.items()}, **limits)
        if not args.categorical:  # beside the drawn box (aspect equal shrinks it inside its place)
            bar = fig.colorbar(intact, cax=ax.inset_axes([1.02, 0.0, 0.03, 1.0]), label=value_label)
        if args.size == "auto":
            area = marker_area(ax, fig, columns["spacing"], args.scale) if "spacing" in columns else 0.6
        else:
            area = float(args.size)
        intact.set_sizes([area])
        broken.set_sizes([max(area, 4.0)])  # an x narrower than 2 pt is a dot
    if failed.any():
        handles.append(Line2D([], [], linestyle="", marker="x", color="k", label="failed (%d)" % failed.sum()))
    if handles:
        ax.legend(handles=handles, loc="best", fontsize=8, framealpha=0.8)
    if args.dimension == 3:
        metadata["sph:note"] = "projection along z of all %d particles, larger z on top" % len(x)
    ax.set_title(literal(args.title) + ("\n" + metadata["sph:note"] if "sph:note" in metadata else ""), fontsize=10)

    fig.canvas.draw()
    if args.dimension != 1 and not args.categorical:
        box = bar.ax.get_window_extent()
        height = fig.bbox.height
        metadata["sph:colorbar"] = "%d %d %d %d" % (math.floor(box.x0), math.floor(height - box.y1),
                                                     math.ceil(box.x1), math.ceil(height - box.y0))
    for item in args.metadata:
        key, _, value = item.partition("=")
        metadata[key] = value
    fig.savefig(args.output, metadata=metadata)


if __name__ == "__main__":
    main()

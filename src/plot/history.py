#!/usr/bin/python3
"""A run's history.csv as grouped line plots against time, one PNG.

usage: history.py history.csv out.png [--title T]

The file (written by `sph run`): comment lines "# sph history: <deck file>  (<title>)" and
"# units: ,s,s,kg,..." (one unit per column, "" for counts; other comment lines are notes),
then a header of column names,
then one row per cycle (numbers; nan where a value is not defined). Each column is placed by its
name into a panel: energies; drifts; maximum density and pressure; the smoothing-length range;
failed particles; the time step; the impact observables (lengths in mm, the front velocity in
km/s) when present; mass; momentum. Any other column goes to a panel of its unit. Lengths are
shown in mm, velocities in km/s, times (t, dt) in s, ms or us by the run's last time.
The PNG carries the text chunks Title and sph:panels (the panel titles, '; ' between them).
"""
import argparse
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from particles import literal, superscripts  # noqa: E402  (beside this script)

# (panel title, columns), in the order drawn; a column absent from the file is skipped.
PANELS = [
    ("energies", ["kinetic_energy", "internal_energy", "total_energy"]),
    ("drifts (relative to the start)", ["energy_drift", "momentum_drift"]),
    ("maximum density", ["max_density"]),
    ("maximum pressure", ["max_pressure"]),
    ("smoothing length range", ["min_h", "max_h"]),
    ("failed particles", ["failed"]),
    ("time step", ["dt"]),
    ("debris cloud and hole", ["debris_front", "debris_front_vertex", "debris_front_mass", "hole_diameter"]),
    ("debris front velocity", ["front_velocity"]),
    ("mass", ["mass"]),
    ("momentum", ["momentum_x", "momentum_y", "momentum_z"]),
]
NOT_PLOTTED = {"cycle", "t"}
# SI unit -> (shown unit, factor)
SHOWN = {"m": ("mm", 1e3), "m/s": ("km/s", 1e-3)}


def read_history(path):
    """(title, names, units, columns) of a history.csv."""
    title, units, names, rows = "", None, None, []
    try:
        with open(path) as handle:
            for number, line in enumerate(handle, 1):
                text = line.strip()
                if not text:
                    continue
                if text.startswith("#"):
                    body = text[1:].strip()
                    if body.startswith("sph history:") and "  (" in body and body.endswith(")"):
                        title = body[body.index("  (") + 3:-1]
                    elif body.startswith("units:"):
                        units = [u.strip() for u in body[len("units:"):].split(",")]
                    continue
                fields = [f.strip() for f in text.split(",")]
                if names is None:
                    names = fields
                    continue
                if len(fields) != len(names):
                    sys.exit("history.py: %s:%d: %d values, the header has %d columns"
                             % (path, number, len(fields), len(names)))
                try:
                    rows.append([float(f) for f in fields])
                except ValueError:
                    sys.exit("history.py: %s:%d: a value that is not a number: %s" % (path, number, text))
    except OSError as err:
        sys.exit("history.py: cannot read %s: %s" % (path, err))
    if names is None:
        sys.exit("history.py: %s has no header line" % path)
    if units is None or len(units) != len(names):
        sys.exit("history.py: %s: the '# units:' line is missing or has not one unit per column" % path)
    if "t" not in names:
        sys.exit("history.py: %s has no column t" % path)
    columns = {n: [r[k] for r in rows] for k, n in enumerate(names)}
    return title, names, dict(zip(names, units)), columns


def time_unit(last):
    """s, ms or us by the run's last time (as sph plot's picture titles)."""
    for above, name, seconds in ((0.1, "s", 1.0), (1e-4, "ms", 1e-3)):
        if last >= above:
            return name, seconds
    return "\u00b5s", 1e-6


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("input")
    parser.add_argument("output")
    parser.add_argument("--title", help="default: the file's deck title")
    args = parser.parse_args()
    title, names, units, columns = read_history(args.input)

    panels, placed = [], set(NOT_PLOTTED)
    for panel_title, wanted in PANELS:
        present = [n for n in wanted if n in columns]
        if present:
            panels.append((panel_title, present))
            placed.update(present)
    by_unit = {}
    for n in names:  # the rest, one panel per unit (mass; momentum components)
        if n not in placed:
            by_unit.setdefault(units[n], []).append(n)
    for unit, present in by_unit.items():
        panels.append((", ".join(present), present))

    t = columns["t"]
    tname, tseconds = time_unit(max([v for v in t if math.isfinite(v)], default=0.0))
    t_shown = [v / tseconds for v in t]
    shown_as = dict(SHOWN, s=(tname, 1.0 / tseconds))
    cols = 2
    rows = max(1, math.ceil(len(panels) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(11, 2.6 * rows), dpi=110, layout="constrained", squeeze=False)
    for ax in axes.flat[len(panels):]:
        ax.set_visible(False)
    for ax, (panel_title, present) in zip(axes.flat, panels):
        panel_units = sorted({units[n] for n in present})
        for n in present:
            shown, factor = shown_as.get(units[n], (units[n], 1.0))
            ax.plot(t_shown, [v * factor for v in columns[n]], label=n, linewidth=1.2)
        shown_units = sorted({shown_as.get(u, (u, 1.0))[0] for u in panel_units})
        unit_text = ", ".join(u for u in shown_units if u)
        ax.set_title(panel_title, fontsize=9)
        ax.set_ylabel(superscripts(unit_text), fontsize=8)
        ax.set_xlabel("t [%s]" % tname, fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(alpha=0.3)
        if len(present) > 1:
            ax.legend(fontsize=7)
    heading = args.title if args.title is not None else title
    fig.suptitle(literal(heading), fontsize=10)
    fig.savefig(args.output, metadata={"Title": heading, "sph:panels": "; ".join(p for p, _ in panels)})


if __name__ == "__main__":
    main()

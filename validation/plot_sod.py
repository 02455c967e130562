#!/usr/bin/python3
"""Plot Sod shock-tube profiles against the exact Riemann solution.

Three panels, as in Fig. 1 of the paper: (a) velocity, (b) pressure,
(c) density versus x. Particles are drawn as small markers; the exact
solution as a line.

Usage:
  plot_sod.py profile.csv out.png [--label NAME] [--exact exact.csv]
              [--title T] [--time t] [--xmin 0 --xmax 1]
  plot_sod.py out.png --csv a.csv --label A --csv b.csv --label B ...

profile.csv: written by sph::validation::write_profile_csv, columns
  x,rho,u,p,e[,rho_exact,u_exact,p_exact,e_exact].
exact.csv:   written by sph::validation::write_exact_csv (dense grid),
  columns x,rho,u,p,e. Without it the exact line is drawn through the
  *_exact columns of the first profile (exact values at particle positions).

Each --label names the CSV given just before it (the positional profile if
no --csv precedes it).
"""
import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (backend must be chosen first)


def literal(text):
    """A title as given (e.g. a deck's): '$' is a dollar, not mathtext."""
    return text.replace("$", r"\$")

PANELS = (("u", "velocity $u$", "(a)"),
          ("p", "pressure $P$", "(b)"),
          ("rho", "density $\\rho$", "(c)"))


def fail(message):
    sys.exit("plot_sod.py: error: " + message)


def read_columns(path, required):
    """Read a numeric CSV into {column: [values]}, sorted by x."""
    try:
        with open(path, newline="") as handle:
            reader = csv.DictReader(handle)
            header = reader.fieldnames or []
            missing = [c for c in required if c not in header]
            if missing:
                fail("%s: missing column(s) %s (header: %s)"
                     % (path, ", ".join(missing), ",".join(header) or "<empty>"))
            data = {name: [] for name in header}
            for line, row in enumerate(reader, start=2):
                for name in header:
                    try:
                        value = float(row[name])
                    except (TypeError, ValueError):
                        fail("%s:%d: column '%s' is not a number: %r"
                             % (path, line, name, row[name]))
                    if not math.isfinite(value):
                        fail("%s:%d: column '%s' is not finite" % (path, line, name))
                    data[name].append(value)
    except OSError as err:
        fail("cannot read %s: %s" % (path, err.strerror or err))
    if not data["x"]:
        fail("%s: no data rows" % path)
    order = sorted(range(len(data["x"])), key=data["x"].__getitem__)
    return {name: [values[i] for i in order] for name, values in data.items()}


class CsvAction(argparse.Action):
    def __call__(self, parser, namespace, value, option_string=None):
        namespace.runs.append([value, None])


class LabelAction(argparse.Action):
    def __call__(self, parser, namespace, value, option_string=None):
        if namespace.runs:
            if namespace.runs[-1][1] is not None:
                parser.error("--label given twice for %s" % namespace.runs[-1][0])
            namespace.runs[-1][1] = value
        elif namespace.first_label is None:
            namespace.first_label = value
        else:
            parser.error("--label given twice for the positional profile")


def parse_args(argv):
    parser = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0],
        usage="%(prog)s [profile.csv] out.png [--csv FILE --label NAME ...] [options]")
    parser.add_argument("files", nargs="+", metavar="[profile.csv] out.png",
                        help="optional profile CSV, then the output image")
    parser.add_argument("--csv", action=CsvAction, metavar="FILE",
                        help="additional profile CSV (repeatable)")
    parser.add_argument("--label", action=LabelAction, metavar="NAME",
                        help="legend label of the preceding CSV")
    parser.add_argument("--exact", metavar="FILE", help="dense exact solution CSV")
    parser.add_argument("--title", default="Sod shock tube")
    parser.add_argument("--time", type=float, help="time of the profiles (shown in the title)")
    parser.add_argument("--xmin", type=float, default=0.0)
    parser.add_argument("--xmax", type=float, default=1.0)
    parser.set_defaults(runs=[], first_label=None)
    args = parser.parse_args(argv)
    if len(args.files) > 2:
        parser.error("expected [profile.csv] out.png, got %d positional arguments"
                     % len(args.files))
    args.output = args.files[-1]
    runs = []
    if len(args.files) == 2:
        runs.append([args.files[0], args.first_label])
    elif args.first_label is not None:
        parser.error("--label before any --csv, but no positional profile given")
    runs += args.runs
    if not runs:
        parser.error("no profile CSV given")
    if not args.xmax > args.xmin:
        parser.error("need --xmax > --xmin")
    args.runs = [(path, label or ("SPH" if len(runs) == 1 else path)) for path, label in runs]
    return args


def main(argv):
    args = parse_args(argv)
    profiles = [(read_columns(path, ("x", "rho", "u", "p")), label)
                for path, label in args.runs]

    if args.exact:
        exact = read_columns(args.exact, ("x", "rho", "u", "p"))
        exact_cols = {"rho": "rho", "u": "u", "p": "p"}
    else:
        exact = profiles[0][0]
        exact_cols = {"rho": "rho_exact", "u": "u_exact", "p": "p_exact"}
        if not all(c in exact for c in exact_cols.values()):
            exact = None  # nothing to draw the exact line from

    fig, axes = plt.subplots(1, 3, figsize=(15, 4.6), constrained_layout=True)
    markers = "os^dv<>"
    for ax, (key, ylabel, tag) in zip(axes, PANELS):
        if exact is not None:
            ax.plot(exact["x"], exact[exact_cols[key]], "k-", lw=1.2, label="exact", zorder=3)
        for k, (data, label) in enumerate(profiles):
            # only the particles inside the window, so that the padding beyond
            # [xmin, xmax] (free ends flying off) does not set the y range
            inside = [i for i, x in enumerate(data["x"]) if args.xmin <= x <= args.xmax]
            ax.plot([data["x"][i] for i in inside], [data[key][i] for i in inside], linestyle="none",
                    marker=markers[k % len(markers)], ms=2.5, alpha=0.8, label=label, zorder=2)
        ax.set_xlim(args.xmin, args.xmax)
        ax.set_xlabel("$x$")
        ax.set_ylabel(ylabel)
        ax.set_title(tag, loc="left")
        ax.grid(alpha=0.3)
    axes[0].legend(loc="best", fontsize="small")

    title = literal(args.title)
    if args.time is not None:
        title += ", $t = %g$" % args.time
    fig.suptitle(title)
    try:
        fig.savefig(args.output, dpi=150)
    except (OSError, ValueError) as err:
        fail("cannot write %s: %s" % (args.output, err))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

#!/usr/bin/env python3
"""Learning curves from a curves.csv written by `ilpo run` or `ilpo sweep`, drawn to a PNG.

usage: scripts/plot_curves.py CURVES.csv --out FIG.png [--group-by COLUMN ...] [--title TEXT]
                              [--score] [--methods ilpo,bco,...]

One panel per environment; x-axis environment interactions. Methods that learn online (ILPO,
BCO) are drawn as the mean over seeds with a 95% confidence band (Student's t over seeds);
methods whose return does not depend on interactions (expert, bc, random) as horizontal lines at
their mean. Curves are grouped by method and by every swept column of a sweep's merged CSV (the
columns between `run` and `env`) that varies within a panel, or by the columns given with
--group-by. With --score, returns are shown as (R - R_random) / (R_expert - R_random) using the
random and expert rows of the same panel. Uses the Agg backend (no display needed); the PNG is written to a temporary name and
renamed, so a reader never sees half a figure. Bad input: one line on stderr, exit status 2.
"""
import argparse
import os
import sys
from collections import OrderedDict

from requires import require
from curves_csv import (REFERENCE_METHODS, BadInput, group_label, mean_and_halfwidth, read_rows,
                        swept_columns, varying_columns)

REFERENCE_STYLE = {"expert": ("black", "--"), "bc": ("tab:green", ":"), "random": ("grey", "-.")}


def curves_by_panel(rows, columns):
    """{env: {label: {interactions: [return per seed]}}}, in order of first appearance."""
    panels = OrderedDict()
    for row in rows:
        label = group_label(row, columns)
        points = panels.setdefault(row["env"], OrderedDict()).setdefault(label, {})
        points.setdefault(row["interactions"], []).append(row["return_mean"])
    return panels


def score_transform(curves):
    """Maps returns to the score using the panel's random and expert means; None without them."""
    anchors = {}
    for label, points in curves.items():
        if label in ("random", "expert"):
            values = [v for vs in points.values() for v in vs]
            anchors[label] = sum(values) / len(values)
    if len(anchors) < 2 or anchors["expert"] == anchors["random"]:
        return None
    lo, hi = anchors["random"], anchors["expert"]
    return lambda r: (r - lo) / (hi - lo)


def plot(panels, out, title, use_score):
    matplotlib = require("matplotlib")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n = len(panels)
    fig, axes = plt.subplots(1, n, figsize=(5.0 * n, 3.8), squeeze=False)
    for ax, (env, curves) in zip(axes[0], panels.items()):
        transform = score_transform(curves) if use_score else None
        if use_score and transform is None:
            raise BadInput(f"--score: panel {env} has no random and expert rows to anchor it")
        f = transform or (lambda r: r)
        x_max = max(t for points in curves.values() for t in points)
        for label, points in curves.items():
            method = label.split(",")[0]
            if method in REFERENCE_METHODS:
                values = [f(v) for vs in points.values() for v in vs]
                color, style = REFERENCE_STYLE[method]
                ax.axhline(sum(values) / len(values), color=color, linestyle=style, label=label)
                continue
            xs = sorted(points)
            stats = [mean_and_halfwidth([f(v) for v in points[x]]) for x in xs]
            means = [m for m, _ in stats]
            line, = ax.plot(xs, means, label=f"{label} (n={len(points[xs[0]])})")
            ax.fill_between(xs, [m - h for m, h in stats], [m + h for m, h in stats],
                            color=line.get_color(), alpha=0.2, linewidth=0)
        ax.set_xlim(0, max(x_max, 1))
        ax.set_title(env)
        ax.set_xlabel("environment interactions")
        ax.set_ylabel("score" if use_score else "return")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="best")
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    directory = os.path.dirname(os.path.abspath(out))
    if not os.path.isdir(directory):
        raise BadInput(f"--out {out}: directory {directory} does not exist")
    temporary = os.path.join(directory, f".{os.path.basename(out)}.tmp{os.getpid()}.png")
    try:
        fig.savefig(temporary, dpi=110)
        os.replace(temporary, out)
    finally:
        if os.path.exists(temporary):
            os.remove(temporary)
    plt.close(fig)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("curves")
    parser.add_argument("--out", required=True)
    parser.add_argument("--group-by", nargs="*", default=None,
                        help="columns that tell curves apart besides method (default: swept keys)")
    parser.add_argument("--title", default="")
    parser.add_argument("--score", action="store_true", help="normalise by random and expert")
    parser.add_argument("--methods", default="", help="comma-separated methods to draw")
    args = parser.parse_args(argv)
    require("matplotlib")  # before reading anything: a missing module is one line, exit 2
    try:
        header, rows = read_rows(args.curves)
        columns = (args.group_by if args.group_by is not None else
                   varying_columns(rows, swept_columns(header)))
        unknown = [c for c in columns if c not in header]
        if unknown:
            raise BadInput(f"{args.curves}: --group-by column(s) {', '.join(unknown)} not in the CSV")
        if args.methods:
            wanted = set(args.methods.split(","))
            rows = [r for r in rows if r["method"] in wanted]
            if not rows:
                raise BadInput(f"{args.curves}: no rows for methods {args.methods}")
        plot(curves_by_panel(rows, columns), args.out, args.title, args.score)
    except BadInput as e:
        print(f"plot_curves.py: {e}", file=sys.stderr)
        return 2
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

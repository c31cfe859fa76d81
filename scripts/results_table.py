#!/usr/bin/env python3
"""A Markdown table of returns at chosen interaction counts from a curves.csv (`ilpo run` or
`ilpo sweep`): per environment and curve (method, plus any swept key that varies), the mean return
over seeds with its 95% confidence half-width, and the number of seeds.

usage: scripts/results_table.py CURVES.csv [--at 50,100,200,500,1000] [--score]

With --score the cells are (R - R_random) / (R_expert - R_random), using the random and expert
rows of the same environment. Bad input: one line on stderr, exit status 2.
"""
import argparse
import sys
from collections import OrderedDict

from curves_csv import (BadInput, group_label, mean_and_halfwidth, read_rows, swept_columns,
                        varying_columns)


def anchors(rows, env):
    means = {}
    for method in ("random", "expert"):
        values = [r["return_mean"] for r in rows if r["env"] == env and r["method"] == method]
        if values:
            means[method] = sum(values) / len(values)
    return means


def table(rows, columns, points, use_score):
    cells = OrderedDict()  # (env, label) -> {interactions: [returns]}
    for row in rows:
        key = (row["env"], group_label(row, columns))
        cells.setdefault(key, {}).setdefault(row["interactions"], []).append(row["return_mean"])
    lines = ["| env | method | " + " | ".join(str(t) for t in points) + " | seeds |",
             "|---|---|" + "---|" * len(points) + "---|"]
    for (env, label), by_t in cells.items():
        transform = lambda r: r
        if use_score:
            a = anchors(rows, env)
            if len(a) < 2 or a["expert"] == a["random"]:
                raise BadInput(f"--score: {env} has no random and expert rows to anchor it")
            transform = lambda r, lo=a["random"], hi=a["expert"]: (r - lo) / (hi - lo)
        texts, seeds = [], 0
        for t in points:
            values = by_t.get(t)  # flat curves (bc, expert, random) have rows at every point too
            if values is None:
                texts.append("")
                continue
            mean, half = mean_and_halfwidth([transform(v) for v in values])
            digits = 3 if use_score else 1
            texts.append(f"{mean:.{digits}f} ± {half:.{digits}f}")
            seeds = max(seeds, len(values))
        lines.append(f"| {env} | {label} | " + " | ".join(texts) + f" | {seeds} |")
    return "\n".join(lines)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("curves")
    parser.add_argument("--at", default="50,100,200,500,1000")
    parser.add_argument("--score", action="store_true")
    args = parser.parse_args(argv)
    try:
        try:
            points = [int(x) for x in args.at.split(",")]
        except ValueError:
            raise BadInput(f"--at {args.at}: expected comma-separated interaction counts")
        header, rows = read_rows(args.curves)
        print(table(rows, varying_columns(rows, swept_columns(header)), points, args.score))
    except BadInput as e:
        print(f"results_table.py: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

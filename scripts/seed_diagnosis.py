#!/usr/bin/env python3
"""Why ILPO seeds fail: one row per ILPO seed of a curves.csv with its returns and the step-1 and
step-2 diagnostics the runner records, the failing seeds marked, and how well each step-1
diagnostic separates the failing seeds from the others.

usage: scripts/seed_diagnosis.py CURVES.csv [--env ENV] [--fail ENV=T:R ...] [--rows failing|all]

A seed fails when its return at T interactions is at or below R. The defaults are the issue's
criteria: Acrobot-v1 below -150 at 100, MountainCar-v0 at -200 at 1000, CartPole-v1 below 475 at
100. Swept keys other than the seed (e.g. ilpo.step1_restarts) split the seeds into groups.
Bad input: one line on stderr, exit status 2.
"""
import argparse
import sys

from curves_csv import BadInput, read_rows, swept_columns

DEFAULT_FAIL = {"CartPole-v1": (100, 474.999), "Acrobot-v1": (100, -150.0001),
                "MountainCar-v0": (1000, -200.0)}

# The step-1 columns that could predict a failure before step 2 runs, and the step-2 ones.
STEP1 = ("step1_val_policy_top_share", "step1_val_l_exp", "step1_val_l_min",
         "step1_val_label_agreement")
STEP2 = ("step2_label_agreement", "step2_remap_accuracy")


def number(row, column):
    try:
        return float(row.get(column, "nan"))
    except ValueError:
        return float("nan")


def separation(failing, passing):
    """The share of (failing, passing) pairs a threshold on the value orders correctly, taking
    the better direction: 1.0 means some threshold splits them exactly (the ROC AUC)."""
    if not failing or not passing:
        return float("nan")
    wins = sum((f > p) + 0.5 * (f == p) for f in failing for p in passing)
    auc = wins / (len(failing) * len(passing))
    return max(auc, 1 - auc)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("curves")
    parser.add_argument("--env", help="only this environment")
    parser.add_argument("--fail", action="append", default=[], metavar="ENV=T:R",
                        help="a seed of ENV fails when its return at T is <= R")
    parser.add_argument("--rows", choices=("failing", "all"), default="failing")
    args = parser.parse_args()
    fail = dict(DEFAULT_FAIL)
    for spec in args.fail:
        try:
            env, rest = spec.split("=", 1)
            t, r = rest.split(":")
            fail[env] = (int(t), float(r))
        except ValueError:
            raise BadInput(f"--fail {spec}: expected ENV=T:R, e.g. MountainCar-v0=1000:-200")
    header, rows = read_rows(args.curves)
    groups_by = [c for c in swept_columns(header) if c != "seed"]
    runs = {}  # (env, group, seed) -> {interactions: row}
    for row in rows:
        if row["method"] != "ilpo" or (args.env and row["env"] != args.env):
            continue
        group = ", ".join(f"{c.split('.')[-1]}={row[c]}" for c in groups_by)
        runs.setdefault((row["env"], group, row["seed"]), {})[row["interactions"]] = row
    if not runs:
        raise BadInput(f"{args.curves}: no ilpo rows" + (f" for {args.env}" if args.env else ""))

    points = (50, 100, 200, 500, 1000)
    cols = ["env", "group", "seed", "fails"] + [f"R@{t}" for t in points] + \
        [c.replace("step1_val_", "val_").replace("step2_", "s2_") for c in STEP1 + STEP2]
    print("| " + " | ".join(cols) + " |")
    print("|" + "---|" * len(cols))
    by_panel = {}
    for (env, group, seed), curve in sorted(runs.items(), key=lambda k: (k[0][0], k[0][1],
                                                                          int(k[0][2]))):
        t_fail, r_fail = fail.get(env, (max(curve), float("-inf")))
        final = curve[max(curve)]
        failed = t_fail in curve and curve[t_fail]["return_mean"] <= r_fail
        by_panel.setdefault((env, group), []).append((failed, final))
        if args.rows == "failing" and not failed:
            continue
        cells = [env, group, seed, "yes" if failed else ""]
        cells += [f"{curve[t]['return_mean']:.1f}" if t in curve else "" for t in points]
        cells += [f"{number(final, c):.4g}" for c in STEP1 + STEP2]
        print("| " + " | ".join(cells) + " |")
    print()
    print("| env | group | failing seeds | " + " | ".join(
        f"{c.replace('step1_val_', 'val_')}: failing / passing median, separation"
        for c in STEP1) + " |")
    print("|" + "---|" * (3 + len(STEP1)))
    for (env, group), seeds in by_panel.items():
        failing = [r for f, r in seeds if f]
        passing = [r for f, r in seeds if not f]
        cells = [env, group, f"{len(failing)} of {len(seeds)}"]
        for c in STEP1:
            fv = sorted(number(r, c) for r in failing)
            pv = sorted(number(r, c) for r in passing)
            med = lambda v: v[len(v) // 2] if v else float("nan")
            cells.append(f"{med(fv):.4g} / {med(pv):.4g}, {separation(fv, pv):.2f}")
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    try:
        main()
    except BadInput as e:
        print(f"seed_diagnosis: {e}", file=sys.stderr)
        sys.exit(2)

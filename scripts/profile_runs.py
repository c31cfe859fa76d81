#!/usr/bin/env python3
"""Where the wall time of finished runs went: per environment and method, the mean seconds of a
run in each phase that `run.json`'s phase_seconds records (experiments/runner/phase_times.h),
as a Markdown table, with the total over all runs.

usage: scripts/profile_runs.py DIR [DIR ...]

DIR is a run's results directory (run.json, curves.csv) or a sweep's (its runs/*/). Runs that
did not finish, or were written by a build that did not record phases, are counted and skipped.
Bad input: one line on stderr, exit status 2.
"""
import csv
import glob
import json
import os
import sys
from collections import OrderedDict

PHASES = ["demonstrations", "reference_returns", "offline", "online", "evaluation", "writing"]


def run_dirs(path):
    if os.path.isfile(os.path.join(path, "run.json")):
        return [path]
    found = sorted(os.path.dirname(p) for p in glob.glob(os.path.join(path, "runs", "*", "run.json")))
    if not found:
        raise ValueError(f"{path}: neither a run's results directory nor a sweep's (no run.json)")
    return found


def env_and_method(run_dir):
    with open(os.path.join(run_dir, "curves.csv"), newline="") as f:
        for row in csv.DictReader(f):
            return row["env"], row["method"]
    raise ValueError(f"{run_dir}/curves.csv: no rows")


def main():
    if len(sys.argv) < 2 or sys.argv[1] in ("-h", "--help"):
        print(__doc__.strip(), file=sys.stderr if len(sys.argv) < 2 else sys.stdout)
        sys.exit(2 if len(sys.argv) < 2 else 0)
    groups = OrderedDict()
    skipped = 0
    try:
        for path in sys.argv[1:]:
            for run_dir in run_dirs(path):
                with open(os.path.join(run_dir, "run.json")) as f:
                    record = json.load(f)
                if record.get("status") != "finished" or "phase_seconds" not in record:
                    skipped += 1
                    continue
                groups.setdefault(env_and_method(run_dir), []).append(record["phase_seconds"])
    except (OSError, ValueError, KeyError) as e:
        print(f"profile_runs.py: error: {e}", file=sys.stderr)
        sys.exit(2)
    if not groups:
        print("profile_runs.py: error: no finished run recorded its phases", file=sys.stderr)
        sys.exit(2)
    print("| env | method | runs | " + " | ".join(PHASES) + " | s per run | s in all |")
    print("|---|---|---:|" + "---:|" * len(PHASES) + "---:|---:|")
    grand = 0.0
    for (env, method), runs in groups.items():
        means = [sum(r.get(p, 0.0) for r in runs) / len(runs) for p in PHASES]
        per_run = sum(means)
        grand += per_run * len(runs)
        print(f"| {env} | {method} | {len(runs)} | " + " | ".join(f"{m:.2f}" for m in means) +
              f" | {per_run:.2f} | {per_run * len(runs):.1f} |")
    print(f"\n{sum(len(r) for r in groups.values())} runs, {grand:.1f} s of run time in all"
          + (f"; {skipped} unfinished or unrecorded runs skipped" if skipped else ""))


if __name__ == "__main__":
    main()

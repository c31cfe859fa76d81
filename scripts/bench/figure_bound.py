#!/usr/bin/env python3
"""The arithmetic bound of a finished sweep: the matrix products its runs' training must do, at
the measured large-product rate, next to the wall time the sweep took.

usage: figure_bound.py SWEEP_DIR BENCH_JSON WALL_SECONDS JOBS

BENCH_JSON is `ilpo bench train --only step1,classifiers --json` from the same invocation: it
gives each network's MFLOP per update and the single-thread sgemm 1024^3 rate. Counted per run,
from its resolved config.yaml and the training-set size its log reports:
  ilpo  step 1: epochs x (train rows // batch) x restarts gradient steps (step1_mflop);
  bc    epochs x (train rows // batch) updates (bc_update_mflop);
  bco   per iteration (interactions / steps_per_iteration): inverse_updates and policy_updates
        updates and one relabelling of the training transitions (bco_relabel_mflop, scaled
        from its 45,000 rows).
Not counted (so the bound is a lower one): ILPO's step 2 (one remap update per interaction),
evaluation episodes, environment steps, process start and file writing.
"""
import csv
import glob
import json
import os
import re
import sys

import yaml


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__.strip())
    sweep_dir, bench_json, wall, jobs = sys.argv[1], sys.argv[2], float(sys.argv[3]), int(sys.argv[4])
    records = json.load(open(bench_json))
    value = {(r["name"], r["env"]): r["value"] for r in records}
    peak = value[("sgemm_1024_gflops", "")]
    per_method = {}
    for run in sorted(glob.glob(os.path.join(sweep_dir, "runs", "*"))):
        config = yaml.safe_load(open(os.path.join(run, "config.yaml")))
        method, env = config["method"], config["env"]["name"]
        log = open(os.path.join(run, "log.txt")).read()
        match = re.search(r"(\d+) train / \d+ validation transitions", log)
        rows = int(match.group(1)) if match else 0
        mflop = 0.0
        if method == "ilpo":
            o = config["ilpo"]
            steps = o["epochs"] * (rows // o["batch_size"]) * o["step1_restarts"]
            mflop = steps * value[("step1_mflop", env)]
        elif method == "bc":
            o = config["bc"]
            mflop = o["epochs"] * (rows // o["batch_size"]) * value[("bc_update_mflop", env)]
        elif method == "bco":
            o = config["bco"]
            iterations = config["schedule"]["interactions"] // o["steps_per_iteration"]
            mflop = iterations * (o["inverse_updates"] * value[("bco_inverse_update_mflop", env)] +
                                  o["policy_updates"] * value[("bco_policy_update_mflop", env)] +
                                  value[("bco_relabel_mflop", env)] * rows / 45000)
        key = (env, method)
        runs, total = per_method.get(key, (0, 0.0))
        per_method[key] = (runs + 1, total + mflop)
    print(f"| env | method | runs | GFLOP per run | bound s per run |")
    print(f"|---|---|---:|---:|---:|")
    all_seconds = 0.0
    for (env, method), (runs, mflop) in sorted(per_method.items()):
        seconds = mflop / 1e3 / peak
        all_seconds += seconds
        print(f"| {env} | {method} | {runs} | {mflop / runs / 1e3:.1f} | {seconds / runs:.2f} |")
    bound = all_seconds / jobs
    print()
    print(f"sgemm 1024^3: {peak:.1f} GFLOP/s per core; products of all runs: {all_seconds:.1f} "
          f"core-seconds; over {jobs} jobs: {bound:.1f} s")
    print(f"wall: {wall:.1f} s = {wall / bound:.2f}x the arithmetic bound")


if __name__ == "__main__":
    main()

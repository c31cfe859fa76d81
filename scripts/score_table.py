#!/usr/bin/env python3
"""Mean return and score (R - R_random) / (R_expert - R_random) over seeds at chosen interaction
counts, from a results directory written by `ilpo run` (curves.csv + summary.csv).

usage: scripts/score_table.py RESULTS_DIR [INTERACTIONS ...]   (default: 0 50 100 500 1000)
"""
import csv
import statistics
import sys


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    results = sys.argv[1]
    points = [int(x) for x in sys.argv[2:]] or [0, 50, 100, 500, 1000]
    summary = list(csv.DictReader(open(f"{results}/summary.csv")))
    expert = float(summary[0]["expert_return"])
    random = float(summary[0]["random_return"])
    returns = {}
    for row in csv.DictReader(open(f"{results}/curves.csv")):
        returns.setdefault(int(row["interactions"]), []).append(float(row["return_mean"]))
    env = summary[0]["env"]
    print(f"{env}: {len(summary)} seeds, R_expert {expert:.2f}, R_random {random:.2f}")
    print("interactions | mean return | std over seeds | score")
    for t in points:
        if t not in returns:
            continue
        r = returns[t]
        mean = statistics.fmean(r)
        std = statistics.pstdev(r) if len(r) > 1 else 0.0
        print(f"{t:12d} | {mean:11.2f} | {std:14.2f} | {(mean - random) / (expert - random):5.3f}")


if __name__ == "__main__":
    main()

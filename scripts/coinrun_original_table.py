#!/usr/bin/env python3
"""The CoinRun tables of issue 29 from a directory written by scripts/coinrun_original_tables.sh:
per level (easy, hard) and evaluation protocol (the paper's, greedy), one row per method and
step-2 variant, the mean ± standard deviation over runs of the final return (the last
evaluation's mean over its episodes), with the number of runs and how many of them reached the
coin in every episode of that evaluation (a final return of 10).

usage: scripts/coinrun_original_table.py OUT

OUT/PROTOCOL/LEVEL/s<S>/curves.csv are the per-(level, step-2 seed) sweeps of
configs/paper/coinrun_original_cpu.yaml. The standard deviation is the sample one (n - 1); with
one run it is 0. Bad input: one line on stderr, exit status 2.
"""
import math
import os
import sys

from curves_csv import BadInput, read_rows

PROTOCOLS = (("paper", "the paper's evaluation: 10 episodes of at most 200 steps, 10% random "
                       "actions"),
             ("greedy", "greedy evaluation: 10 episodes to the level's limit, no random actions"))
LEVELS = (("2", "easy (level 2)"), ("2973", "hard (level 2973)"))

# Row order and names; a row is told by the swept keys its runs set (configs/paper/
# coinrun_original_cpu.yaml's cases). Free resets (train_episode_steps, reset_on_misfit) are
# marked where they are used: they assume the environment can be restarted at will.
ROWS = (
    ("ilpo", {"ilpo.act": "argmax_latent"}, "ILPO, the paper's step 2"),
    ("ilpo", {"ilpo.act": "marginal"}, "ILPO + act: marginal"),
    ("ilpo", {"ilpo.outcome_memory": "true"}, "ILPO + outcome_memory"),
    ("ilpo", {"ilpo.outcome_memory": "true", "ilpo.reset_on_misfit": "true"},
     "ILPO + outcome_memory + reset_on_misfit (free resets)"),
    ("ilpo", {"schedule.train_episode_steps": "50"},
     "ILPO + 50-step training episodes (free resets)"),
    ("ilpo", {"ilpo.act": "marginal", "ilpo.outcome_memory": "true",
              "ilpo.reset_on_misfit": "true", "schedule.train_episode_steps": "50",
              "ilpo.epsilon": ""}, "ILPO, all four additions (free resets)"),
    ("ilpo", {"ilpo.act": "marginal", "ilpo.outcome_memory": "true",
              "ilpo.reset_on_misfit": "true", "schedule.train_episode_steps": "50",
              "ilpo.epsilon": "0.05"}, "ILPO, all four, epsilon 0.05 (the procgen config; free resets)"),
    ("bco", {}, "BCO, the same budget"),
    ("expert", {}, "planner (the expert)"),
    ("random", {}, "random actions"),
)
SWEPT = sorted({k for _, keys, _ in ROWS for k in keys})


def row_name(row):
    for method, keys, name in ROWS:
        if row["method"] != method:
            continue
        # Every swept key a row names must match; keys it does not name must be unset.
        if all(row.get(k, "") == keys.get(k, "") for k in SWEPT):
            return name
    return None


def final_returns(path):
    """{row name: [final return of each run]} of one sweep's merged curves.csv."""
    header, rows = read_rows(path)
    last = {}
    for row in rows:
        run = row.get("run") or f"{row['method']}__s{row['seed']}"
        if run not in last or row["interactions"] >= last[run]["interactions"]:
            last[run] = row
    out = {}
    for run, row in last.items():
        name = row_name(row)
        if name is None:
            raise BadInput(f"{path}: run {run} is none of the table's rows")
        out.setdefault(name, []).append(row["return_mean"])
    return out


def no_finished_runs(path):
    with open(path) as f:
        return sum(1 for line in f if line.strip()) <= 1


def mean_std(values):
    mean = sum(values) / len(values)
    if len(values) < 2:
        return mean, 0.0
    return mean, math.sqrt(sum((v - mean) ** 2 for v in values) / (len(values) - 1))


def main():
    if len(sys.argv) != 2 or sys.argv[1].startswith("-"):
        sys.exit(__doc__)
    out = sys.argv[1]
    if not os.path.isdir(out):
        raise BadInput(f"{out}: not a directory")
    printed = 0
    for protocol, protocol_text in PROTOCOLS:
        for level, level_text in LEVELS:
            base = os.path.join(out, protocol, level)
            if not os.path.isdir(base):
                continue
            returns = {}
            for entry in sorted(os.listdir(base)):
                path = os.path.join(base, entry, "curves.csv")
                if not os.path.isfile(path):
                    continue
                if no_finished_runs(path):  # a sweep still running writes its header first
                    print(f"coinrun_original_table.py: {path}: no finished run yet, left out",
                          file=sys.stderr)
                    continue
                for name, values in final_returns(path).items():
                    returns.setdefault(name, []).extend(values)
            if not returns:
                continue
            print(f"### CoinRun {level_text}, {protocol_text}\n")
            print("| row | final return, mean ± std | runs | runs with every episode at the coin |")
            print("| --- | ---: | ---: | ---: |")
            for _, _, name in ROWS:
                if name not in returns:
                    continue
                values = returns[name]
                mean, std = mean_std(values)
                coin = sum(1 for v in values if v >= 10.0 - 1e-9)
                print(f"| {name} | {mean:.2f} ± {std:.2f} | {len(values)} | {coin}/{len(values)} |")
            print()
            printed += 1
    if not printed:
        raise BadInput(f"{out}: no PROTOCOL/LEVEL/s*/curves.csv below it "
                       "(written by scripts/coinrun_original_tables.sh run)")


if __name__ == "__main__":
    try:
        main()
    except BadInput as e:
        print(f"coinrun_original_table.py: {e}", file=sys.stderr)
        sys.exit(2)

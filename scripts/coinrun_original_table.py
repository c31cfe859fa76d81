#!/usr/bin/env python3
"""The CoinRun tables of issue 29 from directories written by scripts/coinrun_original_tables.sh:
per level (easy, hard), one row per method and step-2 variant and, for each evaluation protocol
(the paper's, greedy), the mean ± standard deviation over runs of the final return (the last
evaluation's mean over its episodes) and how many runs reached the coin in every episode of that
evaluation (a final return of 10). Then the runs' count and their mean minutes; and per step-1
model, from its sweep's OUT/step1/m<K>/curves.csv, its label agreement against the chance level
and the share of the action's uncertainty its labels remove (where the runs report it); and step
1's ceiling from OUT/oracle/LEVEL/m<K>.txt (scripts/coinrun_original_oracle.py).

usage: scripts/coinrun_original_table.py OUT [OUT ...] [--plot FIG.png]
       scripts/coinrun_original_table.py --keep OUT DEST

OUT/rows/LEVEL/s<S>/curves.csv are the per-(level, step-2 seed) sweeps of
configs/paper/coinrun_original_cpu.yaml; each run's curve holds both protocols (return_mean: the
paper's; greedy_return_mean: schedule.greedy_eval_episodes). A sweep's minutes come from its
runs' completion records (runs/*/sweep_run.json), or from the seconds.csv that --keep writes.
The standard deviation is the sample one (n - 1); with one run it is 0.

--plot also draws the figure: one panel per level and protocol, each row's mean return over its
runs against the interactions (the planner and random actions as horizontal lines), written to
a temporary name and renamed.

--keep copies each finished sweep below OUT/rows (every run's record says ok) to
DEST/rows/LEVEL/s<S>, and each finished step-1 sweep OUT/step1/m<K> to DEST/step1/m<K>: its
curves.csv and a seconds.csv of run, seconds; and OUT/oracle/LEVEL/m<K>.txt to
DEST/oracle/LEVEL. It refuses to replace a different curves.csv or oracle file. Bad input: one
line on stderr, exit status 2.
"""
import csv
import glob
import json
import math
import os
import re
import shutil
import sys
import tempfile

from curves_csv import BadInput, read_rows
from requires import require

PROTOCOLS = (("return_mean", "paper's evaluation"), ("greedy_return_mean", "greedy"))
PROTOCOL_TEXT = ("the paper's evaluation: 10 episodes of at most 200 steps, 10% random actions; "
                 "greedy: one episode to the level's 1,000-step limit (10 for random actions), "
                 "no random actions")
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
              "ilpo.reset_on_misfit": "true", "schedule.train_episode_steps": "50"},
     "ILPO, all four additions (free resets)"),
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


def number(path, row, column):
    try:
        return float(row[column])
    except (KeyError, TypeError, ValueError):
        raise BadInput(f"{path}: run {row.get('run')}: column {column} is not a number; "
                       "expected the curves of configs/paper/coinrun_original_cpu.yaml's sweep")


def run_curves(path):
    """{run id: its curve rows in order of interactions} of one sweep's merged curves.csv."""
    _, rows = read_rows(path)
    curves = {}
    for row in rows:
        curves.setdefault(row.get("run") or f"{row['method']}__s{row['seed']}", []).append(row)
    for rows_of_run in curves.values():
        rows_of_run.sort(key=lambda r: r["interactions"])
    return curves


def run_records(sweep):
    """{run id: completion record} below a sweep directory (runs/<id>/sweep_run.json)."""
    records = {}
    for path in glob.glob(os.path.join(sweep, "runs", "*", "sweep_run.json")):
        try:
            with open(path) as f:
                records[os.path.basename(os.path.dirname(path))] = json.load(f)
        except (OSError, ValueError) as e:
            raise BadInput(f"{path}: not a readable completion record ({e})")
    return records


def run_seconds(sweep):
    """{run id: seconds}: from the completion records, or from a kept seconds.csv."""
    kept = os.path.join(sweep, "seconds.csv")
    if os.path.isfile(kept):
        with open(kept, newline="") as f:
            try:
                return {r["run"]: float(r["seconds"]) for r in csv.DictReader(f)}
            except (KeyError, TypeError, ValueError):
                raise BadInput(f"{kept}: expected the columns run, seconds")
    return {run: float(r.get("seconds", 0.0)) for run, r in run_records(sweep).items()
            if r.get("status") == "ok"}


def no_finished_runs(path):
    with open(path) as f:
        return sum(1 for line in f if line.strip()) <= 1


def sweeps(outs, level):
    """The sweep directories of a level below every OUT, in order."""
    found = []
    for out in outs:
        found += sorted(glob.glob(os.path.join(out, "rows", level, "s*")))
    return [s for s in found if os.path.isfile(os.path.join(s, "curves.csv"))]


def step1_diagnostics(outs, level):
    """[(label agreement, its chance level, label information or None)] per step-1 model of the
    level, from OUT/step1/m<K>/curves.csv (the step-1 sweeps, one row per level)."""
    found = []
    for out in outs:
        for path in sorted(glob.glob(os.path.join(out, "step1", "m*", "curves.csv"))):
            for run, curve in run_curves(path).items():
                row = curve[-1]
                if row.get("env.params.start_level") != level:
                    continue
                has_information = row.get("step1_val_label_information") not in (None, "")
                found.append((number(path, row, "step1_val_label_agreement"),
                              number(path, row, "step1_val_label_chance"),
                              number(path, row, "step1_val_label_information")
                              if has_information else None))
    return found


ORACLE_LINE = re.compile(r"oracle \((expected|likeliest)\): return (\S+) after (\d+) steps")


def oracles(outs, level):
    """{rule: [(return, steps)]} per model from OUT/oracle/LEVEL/m<K>.txt
    (scripts/coinrun_original_oracle.py), and the step cap they were played under."""
    found, caps = {}, set()
    for out in outs:
        for path in sorted(glob.glob(os.path.join(out, "oracle", level, "m*.txt"))):
            with open(path) as f:
                text = f.read()
            cap = re.search(r"at most (\d+) steps", text)
            lines = ORACLE_LINE.findall(text)
            if not cap or sorted(rule for rule, _, _ in lines) != ["expected", "likeliest"]:
                raise BadInput(f"{path}: expected the output of scripts/coinrun_original_oracle.py "
                               "(a header and one oracle line per rule)")
            caps.add(int(cap.group(1)))
            for rule, value, steps in lines:
                found.setdefault(rule, []).append((float(value), int(steps)))
    return found, caps


def oracle_text(found, caps):
    """The table's line on step 1's ceiling, or None without oracle files."""
    if not found:
        return None
    parts = []
    for rule, what in (("expected", "the expected-fit rule"),
                       ("likeliest", "the likeliest-latent rule (the paper's step 2 with a "
                                     "perfect remap)")):
        results = found.get(rule, [])
        reached = sorted(steps for value, steps in results if value >= 10.0 - 1e-9)
        span = ""
        if reached:
            span = f" (in {reached[0]}" + (f"-{reached[-1]}" if reached[-1] != reached[0] else "")
            span += " steps)"
        parts.append(f"{what} reaches the coin with {len(reached)} of {len(results)} "
                     f"models{span}")
    cap = "/".join(str(c) for c in sorted(caps))
    return ("Step 1's ceiling (scripts/coinrun_original_oracle.py: `ilpo labels --oracle`, every "
            f"action's outcome known, one episode of at most {cap} steps): " + "; ".join(parts)
            + ".")


def mean_std(values):
    mean = sum(values) / len(values)
    if len(values) < 2:
        return mean, 0.0
    return mean, math.sqrt(sum((v - mean) ** 2 for v in values) / (len(values) - 1))


def cell(values):
    mean, std = mean_std(values)
    coin = sum(1 for v in values if v >= 10.0 - 1e-9)
    return f"{mean:.2f} ± {std:.2f} | {coin}/{len(values)}"


def table(outs, figure):
    """Prints the tables; fills figure[(level, row name)] with (path, curve) per run."""
    for out in outs:
        if not os.path.isdir(out):
            raise BadInput(f"{out}: not a directory")
    printed = 0
    for level, level_text in LEVELS:
        results = {}  # row name -> list of (final row, seconds)
        for sweep in sweeps(outs, level):
            path = os.path.join(sweep, "curves.csv")
            if no_finished_runs(path):  # a sweep still running writes its header first
                print(f"coinrun_original_table.py: {path}: no finished run yet, left out",
                      file=sys.stderr)
                continue
            seconds = run_seconds(sweep)
            for run, curve in run_curves(path).items():
                row = curve[-1]
                name = row_name(row)
                if name is None:
                    raise BadInput(f"{path}: run {run} is none of the table's rows")
                results.setdefault(name, []).append((path, row, seconds.get(run)))
                figure.setdefault((level, name), []).append((path, curve))
        if not results:
            continue
        print(f"### CoinRun {level_text}\n\n{PROTOCOL_TEXT}.\n")
        print("| row | paper's evaluation, mean ± std | at the coin | greedy, mean ± std | "
              "at the coin | runs | minutes a run |")
        print("| --- | ---: | ---: | ---: | ---: | ---: | ---: |")
        for _, _, name in ROWS:
            if name not in results:
                continue
            runs = results[name]
            cells = [cell([number(p, r, column) for p, r, _ in runs]) for column, _ in PROTOCOLS]
            times = [s for _, _, s in runs if s is not None]
            minutes = f"{sum(times) / len(times) / 60:.1f}" if times else "?"
            print(f"| {name} | {cells[0]} | {cells[1]} | {len(runs)} | {minutes} |")
        diagnostics = step1_diagnostics(outs, level)
        if diagnostics:
            agreement = [(a, c) for a, c, _ in diagnostics]
            a = sum(x for x, _ in agreement) / len(agreement)
            c = sum(y for _, y in agreement) / len(agreement)
            better = sum(1 for x, y in agreement if x > y + 1e-9)
            print(f"\nStep 1's validation label agreement with the planner's actions: mean {a:.3f} "
                  f"against {c:.3f} for labels without information, above it on {better} of "
                  f"{len(agreement)} models.")
            information = [i for _, _, i in diagnostics if i is not None]
            if information:
                print(f"The share of the action's uncertainty step 1's labels remove, I(z; a) / "
                      f"H(a) on the validation demonstrations: mean "
                      f"{sum(information) / len(information):.3f} (min {min(information):.3f}, "
                      f"max {max(information):.3f}) on {len(information)} of the "
                      f"{len(diagnostics)} models"
                      + (" (the others' runs predate the column)."
                         if len(information) < len(diagnostics) else "."))
        line = oracle_text(*oracles(outs, level))
        if line:
            print(line)
        print()
        printed += 1
    if not printed:
        raise BadInput(f"{', '.join(outs)}: no rows/LEVEL/s*/curves.csv below it "
                       "(written by scripts/coinrun_original_tables.sh run)")


def rename_into_place(temporary, path):
    """Renames a finished mkstemp file to `path` with the permissions the umask gives a new file
    (mkstemp makes its files private)."""
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(temporary, 0o666 & ~umask)
    os.replace(temporary, path)


def plot(figure, out):
    require("matplotlib")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    levels = [(level, text) for level, text in LEVELS if any(k[0] == level for k in figure)]
    fig, axes = plt.subplots(len(levels), len(PROTOCOLS), figsize=(12, 4.2 * len(levels)),
                             squeeze=False)
    flat = {"planner (the expert)": ("black", "--"), "random actions": ("grey", "-.")}
    for i, (level, level_text) in enumerate(levels):
        for j, (column, protocol_text) in enumerate(PROTOCOLS):
            ax = axes[i][j]
            for _, _, name in ROWS:
                runs = figure.get((level, name))
                if not runs:
                    continue
                points = {}
                for path, curve in runs:
                    for row in curve:
                        points.setdefault(row["interactions"], []).append(
                            number(path, row, column))
                xs = sorted(points)
                means = [sum(points[x]) / len(points[x]) for x in xs]
                label = f"{name} (n={len(runs)})"
                if name in flat:
                    color, style = flat[name]
                    ax.axhline(sum(means) / len(means), color=color, linestyle=style, label=label)
                else:
                    ax.plot(xs, means, label=label)
            ax.set_title(f"CoinRun {level_text}, {protocol_text}")
            ax.set_xlabel("environment interactions (step 2)")
            ax.set_ylabel("return, mean over runs")
            ax.set_ylim(-0.5, 10.5)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=6, loc="best")
    fig.suptitle("The 2018 game's rules, configs/paper/coinrun_original_cpu.yaml")
    fig.tight_layout()
    directory = os.path.dirname(os.path.abspath(out))
    if not os.path.isdir(directory):
        raise BadInput(f"--plot {out}: directory {directory} does not exist")
    fd, temporary = tempfile.mkstemp(dir=directory, prefix=f".{os.path.basename(out)}.",
                                     suffix=".png")
    os.close(fd)
    try:
        fig.savefig(temporary, dpi=100)
        rename_into_place(temporary, out)
    finally:
        if os.path.exists(temporary):
            os.remove(temporary)
    plt.close(fig)


def listed_runs(sweep):
    """How many runs the sweep's sweep.yaml lists: its cases (or 1) times its seeds; 0 without
    one (a sweep that has not started)."""
    path = os.path.join(sweep, "sweep.yaml")
    if not os.path.isfile(path):
        return 0
    yaml = require("yaml")
    try:
        with open(path) as f:
            block = (yaml.safe_load(f) or {}).get("sweep") or {}
    except (OSError, yaml.YAMLError) as e:
        raise BadInput(f"{path}: not a readable sweep.yaml ({e})")
    seeds = block.get("seeds", 1)
    grid = block.get("grid") or {}
    count = (len(seeds) if isinstance(seeds, list) else int(seeds)) * max(
        1, len(block.get("cases") or []))
    for values in grid.values():
        count *= len(values)
    return count


def write_into_place(data, path):
    """Writes bytes to a temporary name beside `path`, then renames: a stopped copy leaves no half
    a file."""
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(path), prefix=f".{os.path.basename(path)}.")
    with os.fdopen(fd, "wb") as f:
        f.write(data)
    rename_into_place(tmp, path)


def copy_unless_kept(source, target):
    """Copies `source` to `target`; False if `target` holds the same bytes already; refuses to
    replace different ones."""
    with open(source, "rb") as f:
        data = f.read()
    if os.path.isfile(target):
        with open(target, "rb") as f:
            if f.read() != data:
                raise BadInput(f"{target}: differs from {source}; not replaced")
        return False
    os.makedirs(os.path.dirname(target), exist_ok=True)
    write_into_place(data, target)
    return True


def keep_sweep(sweep, target):
    """Copies a finished sweep's curves.csv, with a seconds.csv of its runs' times, to `target`;
    False if it is not finished or is kept already."""
    records = run_records(sweep)
    if len(records) < listed_runs(sweep) or any(r.get("status") != "ok" for r in records.values()):
        print(f"coinrun_original_table.py: {sweep}: not finished, not kept", file=sys.stderr)
        return False
    kept_curves = os.path.join(target, "curves.csv")
    if os.path.isfile(kept_curves):
        copy_unless_kept(os.path.join(sweep, "curves.csv"), kept_curves)  # refuses a change
        return False
    os.makedirs(target, exist_ok=True)
    seconds = "run,seconds\n" + "".join(
        f"{run},{float(r.get('seconds', 0.0)):.1f}\n" for run, r in sorted(records.items()))
    # seconds.csv first: a sweep counts as kept once its curves.csv is there.
    write_into_place(seconds.encode(), os.path.join(target, "seconds.csv"))
    copy_unless_kept(os.path.join(sweep, "curves.csv"), kept_curves)
    return True


def keep(out, dest):
    if not os.path.isdir(out):
        raise BadInput(f"{out}: not a directory")
    kept = 0
    to_keep = []  # (sweep, where it is kept)
    for level, _ in LEVELS:
        for sweep in sweeps([out], level):
            to_keep.append((sweep, os.path.join(dest, "rows", level, os.path.basename(sweep))))
    for model in sorted(glob.glob(os.path.join(out, "step1", "m*"))):
        if os.path.isfile(os.path.join(model, "curves.csv")):
            to_keep.append((model, os.path.join(dest, "step1", os.path.basename(model))))
    for sweep, target in to_keep:
        if keep_sweep(sweep, target):
            print(f"kept {sweep} in {target}")
            kept += 1
    for level, _ in LEVELS:
        for source in sorted(glob.glob(os.path.join(out, "oracle", level, "m*.txt"))):
            target = os.path.join(dest, "oracle", level, os.path.basename(source))
            if copy_unless_kept(source, target):
                print(f"kept {source} in {target}")
                kept += 1
    print(f"{kept} sweep(s) and oracle file(s) kept")


def main():
    args = sys.argv[1:]
    if args and args[0] == "--keep":
        if len(args) != 3:
            sys.exit(__doc__)
        return keep(args[1], args[2])
    png = None
    if "--plot" in args:
        at = args.index("--plot")
        if at + 1 >= len(args):
            sys.exit(__doc__)
        png = args[at + 1]
        del args[at:at + 2]
    if not args or any(a.startswith("-") for a in args):
        sys.exit(__doc__)
    figure = {}
    table(args, figure)
    if png:
        plot(figure, png)


if __name__ == "__main__":
    try:
        main()
    except BadInput as e:
        print(f"coinrun_original_table.py: {e}", file=sys.stderr)
        sys.exit(2)

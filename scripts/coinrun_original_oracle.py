#!/usr/bin/env python3
"""Step 1's ceiling for every step-1 model of the CoinRun tables (scripts/coinrun_original_tables.sh):
`ilpo labels MODEL --oracle RULE --max-steps N` on the model's own level, for both rules, written
to OUT/oracle/LEVEL/m<K>.txt (skipped where that file exists).

usage: scripts/coinrun_original_oracle.py OUT [--ilpo BINARY] [--max-steps N]

The oracle plays one episode as a step 2 that knew every action's outcome at every state would
(`ilpo labels --help`): `expected` takes the action whose outcome fits the latent policy's mixture
best, `likeliest` the one whose outcome is closest to the likeliest latent's prediction, which is
the paper's step 2 (act by argmax_z π(z|s)) with a perfect remap. If the oracle does not reach the
coin, no step 2 that acts by its rule can with this model. On one level of the 2018 game the
episode is deterministic, so one episode says it. N defaults to 200, the paper's evaluation cap
(the planner needs 20 steps on the easy level and 71 on the hard one); a failing oracle at the
level's own 1,000 steps costs minutes here.

The models are OUT/step1/m<K>/runs/<run>/seed_<S>/ilpo_step1.pt; each run's config.yaml gives the
env and its params. Defaults: --ilpo build/ilpo --max-steps 200. Bad input: one line on stderr,
exit status 2.
"""
import glob
import os
import re
import subprocess
import sys

from coinrun_original_table import write_into_place
from curves_csv import BadInput
from requires import require

RULES = ("expected", "likeliest")


def env_of(config_path):
    """(env name, 'key=value,...' params, level) from a run's config.yaml."""
    yaml = require("yaml")
    try:
        with open(config_path) as f:
            env = (yaml.safe_load(f) or {}).get("env") or {}
    except (OSError, yaml.YAMLError) as e:
        raise BadInput(f"{config_path}: not a readable config.yaml ({e})")
    params = env.get("params") or {}
    if "name" not in env or "start_level" not in params:
        raise BadInput(f"{config_path}: expected env.name and env.params.start_level")
    text = ",".join(f"{k}={str(v).lower() if isinstance(v, bool) else v}"
                    for k, v in sorted(params.items()))
    return env["name"], text, str(params["start_level"])


def models(out):
    """(K, level, env name, params, checkpoint) for every step-1 model below OUT/step1."""
    found = []
    for model_dir in sorted(glob.glob(os.path.join(out, "step1", "m*"))):
        match = re.fullmatch(r"m(\d+)", os.path.basename(model_dir))
        if not match:
            continue
        for run in sorted(glob.glob(os.path.join(model_dir, "runs", "*"))):
            checkpoints = glob.glob(os.path.join(run, "seed_*", "ilpo_step1.pt"))
            if not checkpoints:
                continue  # a step 1 still training
            name, params, level = env_of(os.path.join(run, "config.yaml"))
            found.append((int(match.group(1)), level, name, params, checkpoints[0]))
    return found


def oracle(ilpo, checkpoint, env, params, rule, max_steps):
    command = [ilpo, "labels", checkpoint, "--env", env, "--env-param", params, "--oracle", rule,
               "--max-steps", str(max_steps)]
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    lines = [l for l in done.stdout.splitlines() if l.startswith(("oracle (", "actions: "))]
    if done.returncode != 0 or len(lines) != 2:
        tail = done.stdout.strip().splitlines()[-1:] or ["no output"]
        raise BadInput(f"{checkpoint}: `{' '.join(command)}` failed (exit {done.returncode}): "
                       f"{tail[0]}")
    return lines


def main():
    args = sys.argv[1:]
    ilpo, max_steps = "build/ilpo", 200
    for flag in ("--ilpo", "--max-steps"):
        if flag in args:
            at = args.index(flag)
            if at + 1 >= len(args):
                sys.exit(__doc__)
            value = args[at + 1]
            del args[at:at + 2]
            if flag == "--ilpo":
                ilpo = value
            elif not value.isdigit() or int(value) < 1:
                raise BadInput(f"--max-steps {value}: expected a step count >= 1")
            else:
                max_steps = int(value)
    if len(args) != 1 or args[0].startswith("-"):
        sys.exit(__doc__)
    out = args[0]
    if not os.path.isdir(os.path.join(out, "step1")):
        raise BadInput(f"{out}: no step1/ below it (written by scripts/coinrun_original_tables.sh "
                       "run)")
    written = 0
    for k, level, env, params, checkpoint in models(out):
        target = os.path.join(out, "oracle", level, f"m{k}.txt")
        if os.path.isfile(target):
            continue
        # The model relative to OUT: a kept copy names nothing of this machine.
        lines = [f"# {os.path.relpath(checkpoint, out)} on {env} {params}, at most {max_steps} "
                 "steps"]
        for rule in RULES:
            lines += oracle(ilpo, checkpoint, env, params, rule, max_steps)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        write_into_place(("\n".join(lines) + "\n").encode(), target)
        print(f"{target}: " + "; ".join(l for l in lines if l.startswith("oracle (")))
        written += 1
    print(f"{written} oracle file(s) written")


if __name__ == "__main__":
    try:
        main()
    except BadInput as e:
        print(f"coinrun_original_oracle.py: {e}", file=sys.stderr)
        sys.exit(2)

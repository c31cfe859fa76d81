#!/usr/bin/env python3
"""Steps per second through the Python bridge (`import ilpo`), against Gymnasium's own Python
environments when its source is given.

usage: scripts/bench_python.py [--build build] [--gymnasium DIR[:DIR...]] [--seconds 2]
                               [--envs CartPole-v1,Acrobot-v1] [--num-envs 16]

Rows, each run for about --seconds with uniformly random actions drawn beforehand:
  ilpo.make            one env, one Python call per step (the per-call cost of pybind11 and of
                       Gymnasium's tuple bounds it)
  ilpo.make_vec(N)     N copies per call (copy=True, Gymnasium's default), counted per env step
  ilpo.make_vec(N) copy=False   the same, observations as a view of the C++ buffer
  gymnasium.make       Gymnasium's own Python env (with the wrappers gymnasium.make adds), when
                       --gymnasium names folders to put first on sys.path (e.g.
                       SRC:SRC/stubs, SRC a folder of Gymnasium's Python sources) or it is installed
The ratio column divides by Gymnasium's single env. Prints a Markdown table.
Run it with Debian's Python (the one the module is built for): /usr/bin/python3 scripts/bench_python.py
"""
import argparse
import os
import sys
import time

from requires import require


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--build", default=os.path.join(os.path.dirname(__file__), "..", "build"))
    p.add_argument("--gymnasium", default="", help="':'-separated folders put first on sys.path")
    p.add_argument("--seconds", type=float, default=2.0)
    p.add_argument("--envs", default="CartPole-v1,Acrobot-v1")
    p.add_argument("--num-envs", type=int, default=16)
    return p.parse_args()


def timed(step_once, seconds):
    """Calls step_once() in batches until `seconds` pass; returns calls per second."""
    calls, start = 0, time.perf_counter()
    while True:
        for _ in range(200):
            step_once()
        calls += 200
        elapsed = time.perf_counter() - start
        if elapsed >= seconds:
            return calls / elapsed


def single_env_rate(env, seconds, np):
    actions = np.random.default_rng(0).integers(0, env.action_space.n, 1 << 16).tolist()
    env.reset(seed=0)
    state = {"k": 0}

    def step_once():
        k = state["k"] = (state["k"] + 1) & 0xFFFF
        _, _, terminated, truncated, _ = env.step(actions[k])
        if terminated or truncated:
            env.reset()

    return timed(step_once, seconds)


def vector_env_rate(venv, seconds, np):
    n = venv.num_envs
    actions = np.random.default_rng(0).integers(0, venv.single_action_space.n, (1024, n))
    venv.reset(seed=0)
    state = {"k": 0}

    def step_once():
        k = state["k"] = (state["k"] + 1) & 1023
        venv.step(actions[k])

    return timed(step_once, seconds) * n


def main():
    args = parse_args()
    np = require("numpy")
    for folder in reversed([p for p in args.gymnasium.split(":") if p]):
        sys.path.insert(0, os.path.abspath(folder))
    sys.path.insert(0, os.path.join(os.path.abspath(args.build), "python"))
    try:
        import ilpo
    except ImportError as e:
        print("bench_python.py: error: cannot import ilpo from %s/python (%s); build with the "
              "Python bindings (pybind11-dev, python3-dev)" % (args.build, e), file=sys.stderr)
        sys.exit(2)
    try:
        import gymnasium
    except ImportError:
        gymnasium = None

    rows = []
    for name in [e for e in args.envs.split(",") if e]:
        reference = None
        if gymnasium is not None:
            reference = single_env_rate(gymnasium.make(name), args.seconds, np)
            rows.append((name, "gymnasium.make (Python)", reference))
        rows.append((name, "ilpo.make", single_env_rate(ilpo.make(name), args.seconds, np)))
        n = args.num_envs
        rows.append((name, "ilpo.make_vec(%d)" % n,
                     vector_env_rate(ilpo.make_vec(name, n), args.seconds, np)))
        rows.append((name, "ilpo.make_vec(%d) copy=False" % n,
                     vector_env_rate(ilpo.make_vec(name, n, copy=False), args.seconds, np)))
        if reference:
            rows = [row + (row[2] / reference,) if row[0] == name else row for row in rows]

    print("| env | how | env steps/s | vs Gymnasium's single env |")
    print("| --- | --- | ---: | ---: |")
    for row in rows:
        ratio = "%.1fx" % row[3] if len(row) > 3 else "-"
        print("| %s | %s | %s | %s |" % (row[0], row[1], "{:,.0f}".format(row[2]), ratio))
    print("\nPython %s, ilpo with%s Gymnasium%s" % (
        sys.version.split()[0], "" if ilpo.HAVE_GYMNASIUM else "out",
        " " + gymnasium.__version__ if gymnasium is not None else ""))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""The return of every constant policy (the same action at every step) under an evaluation
protocol: what a policy that learned nothing about the states can score, as a floor to read a
table's rows against.

usage: PYTHONPATH=build/python scripts/constant_policy_returns.py --env NAME
           [--env-param KEY=VALUE ...] [--episodes N] [--epsilon P] [--max-steps T] [--seed S]

Each of N episodes (reset with seed S + k) takes the constant action at every step, replaced by a
uniformly random action with probability P (the ILPO authors' evaluation: 0.1), and ends at the
env's own end or after T steps (0: the env's limit; the authors': 200). Prints one line per
action: the mean return and how many episodes reached the env's reward threshold, where it has
one. Defaults: 10 episodes, P 0, T 0, S 0. Bad input: one line on stderr, exit status 2.
"""
import argparse
import random
import sys

try:
    from ilpo import _ilpo
except ImportError as e:  # the module needs PYTHONPATH=build/python
    print(f"constant_policy_returns.py: {e} (run with PYTHONPATH=build/python)", file=sys.stderr)
    sys.exit(2)


def main():
    parser = argparse.ArgumentParser(usage=__doc__)
    parser.add_argument("--env", required=True)
    parser.add_argument("--env-param", action="append", default=[])
    parser.add_argument("--episodes", type=int, default=10)
    parser.add_argument("--epsilon", type=float, default=0.0)
    parser.add_argument("--max-steps", type=int, default=0)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    if args.episodes < 1 or not 0.0 <= args.epsilon <= 1.0 or args.max_steps < 0:
        print("constant_policy_returns.py: --episodes must be >= 1, --epsilon in [0, 1], "
              "--max-steps >= 0", file=sys.stderr)
        sys.exit(2)
    params = dict(p.split("=", 1) for p in args.env_param if "=" in p)
    if len(params) != len(args.env_param):
        print("constant_policy_returns.py: --env-param: expected KEY=VALUE", file=sys.stderr)
        sys.exit(2)
    try:
        env = _ilpo.Env(args.env, params)
    except Exception as e:  # the C++ env's own message names the parameter
        print(f"constant_policy_returns.py: --env {args.env}: {e}", file=sys.stderr)
        sys.exit(2)
    spec = env.spec
    threshold = spec.get("reward_threshold")
    draws = random.Random(args.seed)  # one stream, drawn at every step as the evaluation does
    for action in range(spec["num_actions"]):
        returns = []
        for k in range(args.episodes):
            env.reset(args.seed + k)
            total, steps = 0.0, 0
            while True:
                a = action
                if args.epsilon > 0 and draws.random() < args.epsilon:
                    a = draws.randrange(spec["num_actions"])
                _, reward, terminated, truncated, _ = env.step(a)
                total += reward
                steps += 1
                if terminated or truncated or (args.max_steps and steps >= args.max_steps):
                    break
            returns.append(total)
        reached = "" if threshold is None else \
            f", {sum(1 for r in returns if r >= threshold)}/{len(returns)} at {threshold:g}"
        print(f"action {action}: mean return {sum(returns) / len(returns):.2f}{reached}")


if __name__ == "__main__":
    main()

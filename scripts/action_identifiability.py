#!/usr/bin/env python3
"""How much a single transition (s, s') can tell about the action that caused it, on the states
of a demonstration dataset: the ceiling of every learner that labels actions from one step's
frames (ILPO's closest latent, BCO's inverse model).

usage: PYTHONPATH=build/python scripts/action_identifiability.py DATASET_DIR --env NAME
           [--env-param KEY=VALUE ...] [--seed S] [--episodes N]

Each episode of the dataset (a Minari-layout directory written by `ilpo collect` or a run's
demonstration cache) is replayed with its recorded actions from a reset with seed S + k for
episode k (`ilpo collect`'s convention; S defaults to 0). CoinRun with num_levels 1 plays the same
level from every reset, so any S replays it. A replayed frame that differs from the recorded one stops the script. At every
step, every action is tried from the same simulator state (the env's state vector), and the
actions whose next frames are identical, pixel for pixel, form one outcome class. Printed:
- unique: the share of transitions whose action's next frame no other action produces;
- ceiling: the share a Bayes-optimal guesser from (s, s') gets right, knowing the dataset's
  action frequencies (within the taken action's class it guesses the most frequent action);
- chance: the share of the most frequent action (what labels without information reach);
- the mean number of outcome classes per state and the action pairs most often identical.
Bad input: one line on stderr, exit status 2.
"""
import argparse
import collections
import os
import sys

try:
    import h5py
    import numpy as np
    from ilpo import _ilpo
except ImportError as e:  # the module needs PYTHONPATH=build/python
    print(f"action_identifiability.py: {e} (run with PYTHONPATH=build/python)", file=sys.stderr)
    sys.exit(2)


class BadInput(Exception):
    pass


def episodes(dataset, limit):
    path = os.path.join(dataset, "data", "main_data.hdf5")
    if not os.path.isfile(path):
        raise BadInput(f"{dataset}: no data/main_data.hdf5; expected a Minari-layout dataset")
    with h5py.File(path, "r") as f:
        names = sorted((k for k in f.keys() if k.startswith("episode_")),
                       key=lambda k: int(k.split("_")[1]))
        for name in names[:limit] if limit else names:
            group = f[name]
            yield name, np.asarray(group["observations"]), np.asarray(group["actions"])


def main():
    parser = argparse.ArgumentParser(usage=__doc__)
    parser.add_argument("dataset")
    parser.add_argument("--env", required=True)
    parser.add_argument("--env-param", action="append", default=[])
    parser.add_argument("--seed", type=int, default=0, help="episode k is reset with seed + k")
    parser.add_argument("--episodes", type=int, default=0, help="the first N only (0: all)")
    args = parser.parse_args()
    params = {}
    for p in args.env_param:
        if "=" not in p:
            raise BadInput(f"--env-param {p}: expected KEY=VALUE")
        key, value = p.split("=", 1)
        params[key] = value
    try:
        env = _ilpo.Env(args.env, params)
    except Exception as e:  # the C++ env's own message names the parameter
        raise BadInput(f"--env {args.env}: {e}")
    num_actions = env.spec["num_actions"]
    transitions = unique = 0
    classes_total = 0
    taken_counts = collections.Counter()
    same = collections.Counter()  # (a, b) pairs with identical next frames
    # (taken action, its class as a sorted tuple) per transition, for the ceiling
    outcomes = []
    for name, observations, actions in episodes(args.dataset, args.episodes):
        observation = np.asarray(env.reset(args.seed + int(name.split("_")[1])))
        for t, action in enumerate(actions):
            if observation.shape != observations[t].shape or not np.array_equal(
                    observation, observations[t]):
                raise BadInput(f"{args.dataset}: {name} step {t}: the replayed frame differs "
                               "from the recorded one; the env or its parameters are not the "
                               "dataset's, or the env is not deterministic given its reset")
            state, elapsed = env.state(), env.elapsed_steps
            frames = []
            for b in range(num_actions):
                env.set_state(state, elapsed)
                frames.append(np.asarray(env.step(b)[0]).tobytes())
            env.set_state(state, elapsed)
            observation, _, terminated, truncated, _ = env.step(int(action))
            observation = np.asarray(observation)
            groups = collections.defaultdict(list)
            for b, frame in enumerate(frames):
                groups[frame].append(b)
            for members in groups.values():
                for i in members:
                    for j in members:
                        if i < j:
                            same[(i, j)] += 1
            cls = tuple(groups[frames[int(action)]])
            outcomes.append((int(action), cls))
            unique += len(cls) == 1
            classes_total += len(groups)
            taken_counts[int(action)] += 1
            transitions += 1
            if terminated or truncated:
                break
    if not transitions:
        raise BadInput(f"{args.dataset}: no transitions")
    frequency = [taken_counts[a] for a in range(num_actions)]
    correct = sum(1 for a, cls in outcomes if max(cls, key=lambda b: (frequency[b], -b)) == a)
    print(f"{args.dataset}: {transitions} transitions")
    print(f"unique {unique / transitions:.3f}  ceiling {correct / transitions:.3f}  "
          f"chance {max(frequency) / transitions:.3f}  "
          f"outcome classes per state {classes_total / transitions:.2f} of {num_actions}")
    print("action frequencies: " + ", ".join(f"{a}: {frequency[a] / transitions:.3f}"
                                             for a in range(num_actions)))
    print("actions with identical next frames, share of states: " + ", ".join(
        f"{i}={j} {n / transitions:.2f}" for (i, j), n in same.most_common(8)))


if __name__ == "__main__":
    try:
        main()
    except BadInput as e:
        print(f"action_identifiability.py: {e}", file=sys.stderr)
        sys.exit(2)

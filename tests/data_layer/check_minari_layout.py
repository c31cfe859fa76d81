"""Checks that a dataset written by ilpo has Minari's layout, using h5py and numpy only.

Usage: check_minari_layout.py DATASET_DIR
Exits 1 with a message on the first problem; on success prints one JSON line of checksums
(episodes, steps, observation/action/reward sums, flag counts) for the C++ test to compare.
"""
import json
import sys

import h5py
import numpy as np


def fail(message):
    print("layout check failed: " + message)
    sys.exit(1)


def main(dataset_dir):
    with open(dataset_dir + "/data/metadata.json") as f:
        meta = json.load(f)
    for key in ["total_episodes", "total_steps", "dataset_id", "observation_space",
                "action_space", "env_spec", "data_format", "provenance"]:
        if key not in meta:
            fail("metadata.json lacks " + key)
    for key in ["observation_space", "action_space", "env_spec"]:
        if not isinstance(meta[key], str):
            fail(key + " is not a JSON string as in Minari")
    obs_space = json.loads(meta["observation_space"])
    act_space = json.loads(meta["action_space"])
    env_spec = json.loads(meta["env_spec"])
    if obs_space["type"] != "Box" or act_space["type"] != "Discrete":
        fail("unexpected space types")
    if act_space["dtype"] != "int64" or act_space["start"] != 0:
        fail("action space is not Discrete int64 from 0")
    gymnasium_fields = {"id", "entry_point", "reward_threshold", "nondeterministic",
                        "max_episode_steps", "order_enforce", "disable_env_checker", "kwargs",
                        "additional_wrappers", "vector_entry_point"}
    if set(env_spec.keys()) != gymnasium_fields:
        fail("env_spec fields differ from Gymnasium's EnvSpec: %s" % sorted(env_spec.keys()))
    shape = tuple(obs_space["shape"])
    images = obs_space["dtype"] == "uint8"
    if images:
        if obs_space["low"] != 0 or obs_space["high"] != 255 or len(shape) != 3:
            fail("image space must be uint8 (H, W, C) with bounds 0..255")
    else:
        if obs_space["dtype"] != "float32":
            fail("vector observations must be float32")
        low = np.array(obs_space["low"], dtype=np.float32)  # Python's json reads Infinity
        if low.shape != shape or not np.all(low <= np.array(obs_space["high"], np.float32)):
            fail("bad bounds %r" % (obs_space["low"],))
    n = act_space["n"]

    sums = {"episodes": 0, "steps": 0, "obs_sum": 0.0, "action_sum": 0, "reward_sum": 0.0,
            "terminations": 0, "truncations": 0}
    with h5py.File(dataset_dir + "/data/main_data.hdf5", "r") as f:
        expected = ["episode_%d" % i for i in range(meta["total_episodes"])]
        if sorted(f.keys()) != sorted(expected):
            fail("groups %s, expected %s" % (sorted(f.keys()), expected))
        for i, name in enumerate(expected):
            g = f[name]
            obs, actions, rewards = g["observations"], g["actions"], g["rewards"]
            steps = actions.shape[0]
            if int(g.attrs["id"]) != i or int(g.attrs["total_steps"]) != steps:
                fail(name + " attributes id/total_steps are wrong")
            want_dtype = np.uint8 if images else np.float32
            if obs.dtype != want_dtype or obs.shape != (steps + 1,) + shape:
                fail("%s/observations is %s %s" % (name, obs.dtype, obs.shape))
            if images and (obs.chunks != (1,) + shape or obs.compression != "gzip"):
                fail("%s/observations chunks %s compression %s" % (name, obs.chunks, obs.compression))
            if actions.dtype != np.int64 or actions.shape != (steps,):
                fail("%s/actions is %s %s" % (name, actions.dtype, actions.shape))
            if rewards.dtype != np.float64 or rewards.shape != (steps,):
                fail("%s/rewards is %s %s" % (name, rewards.dtype, rewards.shape))
            for key in ["terminations", "truncations"]:
                if g[key].dtype != np.bool_ or g[key].shape != (steps,):
                    fail("%s/%s is %s %s, expected bool" % (name, key, g[key].dtype, g[key].shape))
                sums[key] += int(g[key][()].sum())
            a = actions[()]
            if a.min() < 0 or a.max() >= n:
                fail(name + " has actions outside the space")
            sums["episodes"] += 1
            sums["steps"] += steps
            sums["obs_sum"] += float(obs[()].astype(np.float64).sum())
            sums["action_sum"] += int(a.sum())
            sums["reward_sum"] += float(rewards[()].sum())
    if sums["steps"] != meta["total_steps"]:
        fail("total_steps %d, episodes hold %d" % (meta["total_steps"], sums["steps"]))
    print(json.dumps(sums))


if __name__ == "__main__":
    main(sys.argv[1])

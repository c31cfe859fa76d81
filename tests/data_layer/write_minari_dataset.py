"""Writes a small dataset in Minari's layout with h5py and numpy, as Python tooling would.

Usage: write_minari_dataset.py DATASET_DIR [MODE]

Three episodes of a 3-dimensional float32 observation and 2 actions; episode e has T = 5 + 2e
steps with
    observations[t, d] = float32(e + 0.25 t + 0.01 d)   (T+1 rows)
    actions[t]         = (t + e) % 2
    rewards[t]         = 1 + 0.5 t
    terminations       = last step True for even e;  truncations = last step True for odd e
Storage types vary on purpose: episode 0 uses numpy bool and int64, episode 1 uint8 flags and
int32 actions, episode 2 int8 flags and float32 rewards. metadata.json follows Minari: spaces
and env spec are JSON strings, with an Infinity bound as Python's json writes it.

MODE (default "good") damages one thing, for the reader's error tests: missing_group,
missing_dataset, obs_rows, obs_dtype, nan_obs, zero_length, action_count, reward_rows,
float_actions, bad_flag, nested_obs, jpeg (image observations stored as variable-length JPEG
byte strings, as Minari's jpeg_encoding does). Other modes are other layouts that Minari itself
writes and that must load:
  minari    metadata.json exactly as Minari 0.5.3's writer leaves it (json.dump in one line, Box
            bounds as full lists from tolist(), jpeg_encoding, author as a list,
            ref_min_score / ref_max_score, a Gymnasium entry point, Infinity bounds)
  float64   a Box float64 observation space with float64 observations (a Gymnasium env that
            observes float64); the values are the good ones
  no_env_spec  no env_spec key (Minari's create_dataset_from_buffers without an env)
"""
import json
import os
import sys

import h5py
import numpy as np


def episode(e):
    steps = 5 + 2 * e
    t = np.arange(steps + 1, dtype=np.float64)[:, None]
    d = np.arange(3, dtype=np.float64)[None, :]
    obs = (e + 0.25 * t + 0.01 * d).astype(np.float32)
    actions = (np.arange(steps) + e) % 2
    rewards = 1.0 + 0.5 * np.arange(steps)
    term = np.zeros(steps, dtype=bool)
    trunc = np.zeros(steps, dtype=bool)
    (term if e % 2 == 0 else trunc)[-1] = True
    return obs, actions, rewards, term, trunc


def main(dataset_dir, mode):
    os.makedirs(dataset_dir + "/data", exist_ok=True)
    total_steps = 0
    with h5py.File(dataset_dir + "/data/main_data.hdf5", "w", track_order=True) as f:
        for e in range(3):
            obs, actions, rewards, term, trunc = episode(e)
            name = e + 1 if (mode == "missing_group" and e >= 1) else e
            g = f.create_group("episode_%d" % name)
            if mode == "obs_rows" and e == 2:
                obs = obs[:-1]
            if mode == "obs_dtype" and e == 2:
                obs = obs.astype(np.int32)
            if mode == "nan_obs" and e == 2:
                obs[3, 1] = np.nan
            if mode == "zero_length" and e == 2:
                obs, actions, rewards, term, trunc = obs[:1], actions[:0], rewards[:0], term[:0], trunc[:0]
            if mode == "action_count" and e == 2:
                actions = actions[:-1]
            if mode == "reward_rows" and e == 2:
                rewards = rewards[:-2]
            if mode == "float_actions" and e == 2:
                actions = actions.astype(np.float64)
            steps = len(actions)
            g.attrs["id"] = e
            g.attrs["total_steps"] = steps
            total_steps += steps
            if mode == "float64":
                obs = obs.astype(np.float64)
            if mode == "nested_obs" and e == 2:
                g.create_group("observations").create_dataset("x", data=obs)
            elif mode == "jpeg":
                frames = np.empty(len(obs), dtype=object)
                for i in range(len(obs)):
                    frames[i] = np.frombuffer(b"\xff\xd8 not really a JPEG %d" % i, np.uint8)
                g.create_dataset("observations", data=frames, dtype=h5py.vlen_dtype(np.uint8))
            else:
                g.create_dataset("observations", data=obs, chunks=True, maxshape=(None, 3))
            if actions.dtype.kind == "i":
                actions = actions.astype(np.int32 if e == 1 else np.int64)
            g.create_dataset("actions", data=actions)
            g.create_dataset("rewards", data=rewards.astype(np.float32 if e == 2 else np.float64))
            if e == 1:
                term, trunc = term.astype(np.uint8), trunc.astype(np.uint8)
            if e == 2:
                term, trunc = term.astype(np.int8), trunc.astype(np.int8)
            if mode == "bad_flag" and e == 2:
                term[0] = 2
            g.create_dataset("terminations", data=term)
            if not (mode == "missing_dataset" and e == 2):
                g.create_dataset("truncations", data=trunc)

    obs_space = {"type": "Box", "dtype": "float64" if mode == "float64" else "float32",
                 "shape": [3],
                 "low": [-float("inf"), -10.0, 0.0], "high": [float("inf"), 10.0, 1.5]}
    if mode == "jpeg":
        obs_space = {"type": "Box", "dtype": "uint8", "shape": [32, 32, 3],
                     "low": np.zeros((32, 32, 3), np.uint8).tolist(),
                     "high": np.full((32, 32, 3), 255, np.uint8).tolist()}
    env_spec = {"id": "Toy-v0", "entry_point": "toy:Toy", "reward_threshold": 12.5,
                "nondeterministic": False, "max_episode_steps": 9, "order_enforce": True,
                "disable_env_checker": False, "kwargs": {"size": 3, "mode": "easy"},
                "additional_wrappers": [], "vector_entry_point": None}
    metadata = {
        "total_episodes": 3,
        "total_steps": total_steps,
        "data_format": "hdf5",
        "dataset_id": "toy/python-v0",
        "minari_version": "0.5.0",
        "observation_space": json.dumps(obs_space),
        "action_space": json.dumps({"type": "Discrete", "dtype": "int64", "start": 0, "n": 2}),
        "env_spec": json.dumps(env_spec),
    }
    if mode == "no_env_spec":
        del metadata["env_spec"]
    if mode == "jpeg":
        metadata["jpeg_encoding"] = True
    if mode == "minari":
        # As MinariStorage.new then update_metadata write it (key order, one line).
        env_spec["entry_point"] = "gymnasium.envs.classic_control.cartpole:CartPoleEnv"
        env_spec["kwargs"] = {"sutton_barto_reward": False}
        metadata = {
            "total_episodes": 3, "total_steps": total_steps, "data_format": "hdf5",
            "jpeg_encoding": True,
            "observation_space": json.dumps(obs_space),
            "action_space": metadata["action_space"],
            "env_spec": json.dumps(env_spec),
            "dataset_id": "toy/minari-written-v3", "algorithm_name": "random",
            "author": ["A. Person", "B. Person"], "author_email": ["a@example.org"],
            "code_permalink": "https://example.org/code", "description": "toy",
            "minari_version": "0.5.3", "eval_env_spec": json.dumps(env_spec),
            "ref_max_score": 30.5, "ref_min_score": 4.25, "num_episodes_average_score": 100,
            "dataset_size": 0.1,
        }
    with open(dataset_dir + "/data/metadata.json", "w") as f:
        json.dump(metadata, f)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else "good")

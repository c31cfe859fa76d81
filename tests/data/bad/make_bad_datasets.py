"""Writes the dataset half of the bad-input corpus (and the valid dataset it damages).

Usage: /usr/bin/python3 make_bad_datasets.py [OUT_DIR [DIVERGE_DIR]]
(defaults: datasets/ and diverge/ next to this file)

Each OUT_DIR/NAME/ is a Minari-layout dataset (data/main_data.hdf5, data/metadata.json) recorded
"on CartPole-v1", plus expect.txt: a fragment of the one-line error `ilpo run` must give for it.
`valid` is the undamaged dataset: six episodes of 20 steps with observations
    observations[t, d] = float32(0.01 * (e + 1) * (t + 1) * (d + 1)) (T+1 rows, 4 columns)
    actions[t] = (t + e) % 2, rewards 1, the last step terminated
(the loader checks layout, types and counts, not dynamics). Every other dataset is `valid` with
one thing wrong. Deterministic: re-running it rewrites the same bytes up to HDF5's timestamps
(none are written: track_times=False).
"""
import json
import os
import shutil
import sys

import h5py
import numpy as np

EPISODES, STEPS, OBS = 6, 20, 4


def episode(e):
    t = np.arange(STEPS + 1, dtype=np.float64)[:, None]
    d = np.arange(OBS, dtype=np.float64)[None, :]
    obs = (0.01 * (e + 1) * (t + 1) * (d + 1)).astype(np.float32)
    actions = ((np.arange(STEPS) + e) % 2).astype(np.int64)
    rewards = np.ones(STEPS, dtype=np.float64)
    term = np.zeros(STEPS, dtype=bool)
    term[-1] = True
    trunc = np.zeros(STEPS, dtype=bool)
    return {"observations": obs, "actions": actions, "rewards": rewards,
            "terminations": term, "truncations": trunc}


def metadata(total_steps):
    obs_space = {"type": "Box", "dtype": "float32", "shape": [OBS],
                 "low": [-4.8, -float("inf"), -0.41887903213500977, -float("inf")],
                 "high": [4.8, float("inf"), 0.41887903213500977, float("inf")]}
    env_spec = {"id": "CartPole-v1", "entry_point": "ilpo:CartPole-v1", "reward_threshold": 475.0,
                "nondeterministic": False, "max_episode_steps": 500, "order_enforce": True,
                "disable_env_checker": False, "kwargs": {}, "additional_wrappers": [],
                "vector_entry_point": None}
    return {
        "total_episodes": EPISODES,
        "total_steps": total_steps,
        "data_format": "hdf5",
        "dataset_id": "ilpo/CartPole-v1/bad-corpus",
        "observation_space": obs_space,
        "action_space": {"type": "Discrete", "dtype": "int64", "start": 0, "n": 2},
        "env_spec": env_spec,
        "provenance": {"created": "2026-01-01T00:00:00Z", "env_name": "CartPole-v1",
                       "env_params": {}, "expert": "scripted", "noise": 0.0, "seed": 0,
                       "ilpo_version": "0.1.0"},
    }


def write(dir_, episodes, meta, expect):
    if os.path.exists(dir_):
        shutil.rmtree(dir_)
    os.makedirs(dir_ + "/data")
    with h5py.File(dir_ + "/data/main_data.hdf5", "w", track_order=True) as f:
        for name, fields in episodes:
            g = f.create_group(name)
            steps = len(fields.get("actions", []))
            g.attrs["id"] = int(name.split("_")[-1]) if name.split("_")[-1].isdigit() else 0
            g.attrs["total_steps"] = steps
            for key, value in fields.items():
                g.create_dataset(key, data=value, track_times=False)
    if meta is not None:
        m = dict(meta)
        # Minari keeps the spaces and the env spec as JSON strings inside the JSON.
        for key in ("observation_space", "action_space", "env_spec"):
            if isinstance(m.get(key), dict):
                m[key] = json.dumps(m[key])
        with open(dir_ + "/data/metadata.json", "w") as f:
            json.dump(m, f, indent=2)
    with open(dir_ + "/expect.txt", "w") as f:
        f.write(expect + "\n")


def variants():
    """(name, expected error fragment, how the valid dataset is damaged)."""
    def eps(change=None):
        out = [("episode_%d" % e, episode(e)) for e in range(EPISODES)]
        if change:
            change(out)
        return out

    def meta(change=None):
        m = metadata(EPISODES * STEPS)
        if change:
            change(m)
        return m

    def set_field(e, key, value):
        return lambda out: out[e][1].__setitem__(key, value)

    def nan_obs(out):
        out[2][1]["observations"][3, 1] = np.nan

    def inf_obs(out):
        out[4][1]["observations"][0, 0] = np.inf

    def drop_key(e, key):
        return lambda out: out[e][1].pop(key)

    def zero_length(out):
        out[3] = ("episode_3", {"observations": episode(3)["observations"][:1],
                                "actions": np.zeros(0, np.int64), "rewards": np.zeros(0),
                                "terminations": np.zeros(0, bool),
                                "truncations": np.zeros(0, bool)})

    def zero_length_meta(m):
        m["total_steps"] = EPISODES * STEPS - STEPS

    def combine(*fs):
        def run(x):
            for f in fs:
                f(x)
        return run

    def set_meta(key, value):
        return lambda m: m.__setitem__(key, value)

    def set_space(space, key, value):
        return lambda m: m[space].__setitem__(key, value)

    def acrobot_shaped(out):
        # Six columns and three actions, as Acrobot-v1 observes and acts.
        for _, fields in out:
            fields["observations"] = np.tile(fields["observations"][:, :1], (1, 6)) * 0.1
            fields["actions"] = fields["actions"] + 1

    def without_env_spec(m):
        del m["env_spec"]
        del m["provenance"]
        m["observation_space"]["shape"] = [6]
        m["observation_space"]["low"] = [-1.0] * 4 + [-12.566370964050293, -28.274333953857422]
        m["observation_space"]["high"] = [1.0] * 4 + [12.566370964050293, 28.274333953857422]
        m["action_space"]["n"] = 3

    ep2 = episode(2)
    return [
        ("valid", "", eps(), meta()),
        ("missing_group", "holds 5 episode groups", eps(lambda o: o.pop()), meta()),
        ("renamed_group", "missing group episode_5",
         eps(lambda o: o.__setitem__(5, ("episode_6", o[5][1]))), meta()),
        ("missing_actions", "missing dataset episode_2/actions", eps(drop_key(2, "actions")), meta()),
        ("obs_rows", "episode_1/observations has 20 rows, expected 21",
         eps(set_field(1, "observations", episode(1)["observations"][:-1])), meta()),
        ("obs_width", "episode_2/observations",
         eps(set_field(2, "observations", np.zeros((STEPS + 1, 5), np.float32))), meta()),
        ("obs_dtype", "episode_2/observations has type int32",
         eps(set_field(2, "observations", ep2["observations"].astype(np.int32))), meta()),
        ("nan_obs", "episode_2/observations row 3 holds NaN", eps(nan_obs), meta()),
        ("inf_obs", "episode_4/observations", eps(inf_obs), meta()),
        ("zero_length", "episode_3 is empty", eps(zero_length), meta(zero_length_meta)),
        ("action_count", "has 21 rows, expected 20",
         eps(set_field(2, "actions", ep2["actions"][:-1])), meta()),
        ("action_range", "episode_2/actions",
         eps(set_field(2, "actions", np.full(STEPS, 7, np.int64))), meta()),
        ("float_actions", "episode_2/actions has type float64",
         eps(set_field(2, "actions", ep2["actions"].astype(np.float64))), meta()),
        ("reward_rows", "episode_2/rewards has 18 rows, expected 20",
         eps(set_field(2, "rewards", ep2["rewards"][:-2])), meta()),
        ("bad_flag", "episode_2/terminations[0] = 2",
         eps(set_field(2, "terminations", np.array([2] + [0] * (STEPS - 1), np.int8))), meta()),
        ("total_steps", "total_steps", eps(), meta(set_meta("total_steps", 999))),
        ("total_episodes", "total_episodes", eps(), meta(set_meta("total_episodes", 7))),
        ("obs_space_shape", "observation", eps(), meta(set_space("observation_space", "shape", [3]))),
        ("obs_space_dtype", "observation", eps(), meta(set_space("observation_space", "dtype", "uint8"))),
        ("action_space_size", "3 actions", eps(), meta(set_space("action_space", "n", 3))),
        ("other_env", "recorded on Acrobot-v1", eps(),
         meta(combine(set_space("env_spec", "id", "Acrobot-v1"),
                      lambda m: m["provenance"].__setitem__("env_name", "Acrobot-v1")))),
        ("no_metadata", "metadata.json", eps(), None),
        ("no_env_spec", "no env_spec says which environment recorded it, and its spaces "
         "(float32 [6], 3 actions) are not CartPole-v1's (float32 [4], 2 actions): "
         "give --set env.name=Acrobot-v1", eps(acrobot_shaped), meta(without_env_spec)),
    ]


def main(out):
    os.makedirs(out, exist_ok=True)
    for name, expect, episodes, meta in variants():
        write(os.path.join(out, name), episodes, meta, expect)
    valid = os.path.join(out, "valid", "data")
    # Damage to the files themselves, starting from the valid bytes.
    raw = open(os.path.join(valid, "main_data.hdf5"), "rb").read()
    for name, expect, data in [
        ("truncated_hdf5", "main_data.hdf5", raw[: len(raw) // 2]),
        ("empty_hdf5", "main_data.hdf5", b""),
        ("not_hdf5", "main_data.hdf5", b"this is not an HDF5 file\n" * 40),
    ]:
        shutil.copytree(os.path.join(out, "valid"), os.path.join(out, name), dirs_exist_ok=True)
        with open(os.path.join(out, name, "data", "main_data.hdf5"), "wb") as f:
            f.write(data)
        with open(os.path.join(out, name, "expect.txt"), "w") as f:
            f.write(expect + "\n")
    text = open(os.path.join(valid, "metadata.json")).read()
    for name, expect, data in [
        ("metadata_syntax", "metadata.json", text[: len(text) // 2]),
        ("metadata_not_object", "metadata.json", "[1, 2, 3]\n"),
    ]:
        shutil.copytree(os.path.join(out, "valid"), os.path.join(out, name), dirs_exist_ok=True)
        with open(os.path.join(out, name, "data", "metadata.json"), "w") as f:
            f.write(data)
        with open(os.path.join(out, name, "expect.txt"), "w") as f:
            f.write(expect + "\n")


def write_diverging(out):
    """A valid dataset whose step-1 losses overflow float32: observations of 1e30 and -1e30."""
    def huge(e):
        fields = episode(e)
        sign = np.where(np.arange(STEPS + 1) % 2 == 0, 1.0, -1.0)[:, None]
        fields["observations"] = (1e30 * sign * np.ones((1, OBS))).astype(np.float32)
        return fields
    meta = metadata(EPISODES * STEPS)
    meta["observation_space"]["low"] = [-float("inf")] * OBS
    meta["observation_space"]["high"] = [float("inf")] * OBS
    write(os.path.join(out, "huge_obs"), [("episode_%d" % e, huge(e)) for e in range(EPISODES)],
          meta, "not finite")


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "datasets"))
    write_diverging(sys.argv[2] if len(sys.argv) > 2 else os.path.join(here, "diverge"))

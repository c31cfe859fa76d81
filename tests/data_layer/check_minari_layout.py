"""Checks that a dataset written by ilpo has Minari's layout, using h5py and numpy only.

Usage: check_minari_layout.py DATASET_DIR
Exits 1 with a message on the first problem; on success prints one JSON line of checksums
(episodes, steps, observation/action/reward sums, flag counts) for the C++ test to compare.

Besides the HDF5 layout it applies the rules Minari 0.5.3's own reader applies (MinariStorage.read,
minari.serialization.deserialize_space, MinariDataset.__init__ and parse_dataset_id) and that
Gymnasium's Box and EnvSpec impose, re-stated here so that the check needs neither package:
the keys Minari reads, spaces stored as JSON strings, Box bounds that np.array(bounds, dtype)
turns into arrays of the space's shape, a dataset id of the form (namespace/)name-vN, a
supported minari_version, jpeg_encoding false for image spaces, an env spec with exactly
EnvSpec's fields, and for classic control Gymnasium's own entry point with typed kwargs.
"""
import json
import re
import sys

import h5py
import numpy as np


def fail(message):
    print("layout check failed: " + message)
    sys.exit(1)


# minari/dataset/minari_dataset.py (0.5.3)
VERSION_RE = r"(?:-v(?P<version>\d+))"
DATASET_NAME_RE = r"(?:(?P<dataset>[-_\w]+?))"
NAMESPACE_RE = r"(?:(?P<namespace>[-_\w][-_\w/]*[-_\w]+)\/)"
DATASET_ID_RE = re.compile(rf"^{NAMESPACE_RE}?{DATASET_NAME_RE}{VERSION_RE}?$")
# minari/__init__.py (0.5.3)
SUPPORTED_DATASET_VERSIONS = {"0.4.0", "0.4.1", "0.4.2", "0.4.3", "0.5.0", "0.5.1", "0.5.2",
                              "0.5.3"}
# The fields of gymnasium.envs.registration.EnvSpec that to_json writes.
GYMNASIUM_FIELDS = {"id", "entry_point", "reward_threshold", "nondeterministic",
                    "max_episode_steps", "order_enforce", "disable_env_checker", "kwargs",
                    "additional_wrappers", "vector_entry_point"}
# Gymnasium's registrations of the environments ilpo reproduces, and their constructors' kwargs.
GYMNASIUM_ENVS = {
    "CartPole-v0": ("gymnasium.envs.classic_control.cartpole:CartPoleEnv", {"sutton_barto_reward"}),
    "CartPole-v1": ("gymnasium.envs.classic_control.cartpole:CartPoleEnv", {"sutton_barto_reward"}),
    "Acrobot-v1": ("gymnasium.envs.classic_control.acrobot:AcrobotEnv", set()),
    "MountainCar-v0": ("gymnasium.envs.classic_control.mountain_car:MountainCarEnv", set()),
}


def parse_dataset_id(dataset_id):
    """Minari's parse_dataset_id: the version is optional in the regex but int() needs it."""
    match = DATASET_ID_RE.fullmatch(dataset_id)
    if not match or match.group("version") is None:
        fail("dataset_id %r is not (namespace/)name-vN as Minari parses it" % dataset_id)
    return match.group("namespace", "dataset", "version")


def box_bounds(space, key):
    """As Minari's _deserialize_box and Gymnasium's Box: np.array(bounds, dtype) of the shape."""
    shape = tuple(space["shape"])
    bounds = np.array(space[key], dtype=space["dtype"])
    if bounds.shape != shape:
        fail("observation_space.%s has shape %s as Minari reads it, expected %s"
             % (key, bounds.shape, shape))
    return bounds


def is_image_space(space, low, high):
    """minari.dataset.minari_storage.is_image_space."""
    shape = space["shape"]
    return (len(shape) in (2, 3) and shape[0] >= 32 and shape[1] >= 32
            and space["dtype"] == "uint8" and np.all(low == 0) and np.all(high == 255))


def check_env_spec(env_spec):
    if set(env_spec.keys()) != GYMNASIUM_FIELDS:
        fail("env_spec fields differ from Gymnasium's EnvSpec: %s" % sorted(env_spec.keys()))
    if not isinstance(env_spec["additional_wrappers"], list):
        fail("env_spec.additional_wrappers must be a list")
    kwargs = env_spec["kwargs"]
    if not isinstance(kwargs, dict) or "max_episode_steps" in kwargs:
        fail("env_spec.kwargs must be a dict without max_episode_steps: %r" % (kwargs,))
    steps = env_spec["max_episode_steps"]
    if not isinstance(steps, int) or isinstance(steps, bool) or steps <= 0:
        fail("env_spec.max_episode_steps must be a positive integer: %r" % (steps,))
    gym = GYMNASIUM_ENVS.get(env_spec["id"])
    if gym is not None and env_spec["entry_point"].startswith("gymnasium."):
        entry_point, accepted = gym
        if env_spec["entry_point"] != entry_point:
            fail("env_spec.entry_point %r, Gymnasium's is %r" % (env_spec["entry_point"], entry_point))
        for key, value in kwargs.items():
            if key not in accepted:
                fail("%s's constructor takes no kwarg %r" % (entry_point, key))
            if not isinstance(value, bool):
                fail("env_spec.kwargs.%s must be a JSON boolean, got %r" % (key, value))
    elif not env_spec["entry_point"].startswith("ilpo:"):
        fail("env_spec.entry_point %r is neither Gymnasium's nor ilpo:" % env_spec["entry_point"])
    for key, value in kwargs.items():
        if isinstance(value, str) and (value in ("true", "false") or looks_numeric(value)):
            fail("env_spec.kwargs.%s is the string %r, expected a typed value" % (key, value))


def looks_numeric(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def main(dataset_dir):
    with open(dataset_dir + "/data/metadata.json") as f:
        meta = json.load(f)
    # MinariStorage.read and MinariDataset.__init__ index these; provenance is ilpo's own.
    for key in ["total_episodes", "total_steps", "dataset_id", "minari_version", "observation_space",
                "action_space", "env_spec", "data_format", "jpeg_encoding", "provenance"]:
        if key not in meta:
            fail("metadata.json lacks " + key)
    for key in ["observation_space", "action_space", "env_spec"]:
        if not isinstance(meta[key], str):
            fail(key + " is not a JSON string as in Minari")
    if meta["data_format"] != "hdf5":
        fail("data_format is not hdf5")
    if not isinstance(meta["minari_version"], str) or \
            meta["minari_version"] not in SUPPORTED_DATASET_VERSIONS:
        fail("minari_version %r is not one Minari 0.5.3 supports" % (meta["minari_version"],))
    parse_dataset_id(meta["dataset_id"])
    for key in ["algorithm_name", "code_permalink"]:
        if not isinstance(meta.get(key), str):
            fail(key + " must be a string")
    if not isinstance(meta.get("author"), list) or not all(isinstance(a, str) for a in meta["author"]):
        fail("author must be a list of strings (Minari stores its set as one)")
    refs = [k for k in ("ref_min_score", "ref_max_score") if k in meta]
    if refs and (len(refs) != 2 or not all(isinstance(meta[k], (int, float)) for k in refs)):
        fail("ref_min_score and ref_max_score must both be numbers")
    obs_space = json.loads(meta["observation_space"])
    act_space = json.loads(meta["action_space"])
    env_spec = json.loads(meta["env_spec"])
    if obs_space["type"] != "Box" or act_space["type"] != "Discrete":
        fail("unexpected space types")
    if act_space["dtype"] != "int64" or act_space["start"] != 0:
        fail("action space is not Discrete int64 from 0")
    check_env_spec(env_spec)
    shape = tuple(obs_space["shape"])
    images = obs_space["dtype"] == "uint8"
    low, high = box_bounds(obs_space, "low"), box_bounds(obs_space, "high")
    if images:
        if len(shape) != 3 or not np.all(low == 0) or not np.all(high == 255):
            fail("image space must be uint8 (H, W, C) with bounds 0..255")
        if is_image_space(obs_space, low, high) and meta["jpeg_encoding"] is not False:
            fail("jpeg_encoding must be false: the frames are raw arrays")
    else:
        if obs_space["dtype"] != "float32":
            fail("vector observations must be float32")
        if not np.all(low <= high):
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

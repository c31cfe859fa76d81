"""The C++ environment registry from Python: ilpo.envs(), and the EnvSpec of each env."""
from ilpo import _gymnasium as gym
from ilpo import _ilpo


def envs():
    """Every registered environment: a list of dicts with name, description, params (each a dict
    of name, default, help; values are given to ilpo.make as keyword arguments) and spec (the
    spec with the default parameters: id, dtype, shape, low, high, num_actions,
    max_episode_steps, reward_threshold)."""
    return _ilpo.registrations()


def env_spec(name, params, spec):
    """A Gymnasium EnvSpec (or its stand-in) from which `spec.make()` builds the same env again."""
    return gym.EnvSpec(
        id=name,
        entry_point="ilpo.env:IlpoEnv",
        reward_threshold=spec["reward_threshold"],
        nondeterministic=False,
        max_episode_steps=spec["max_episode_steps"],
        kwargs={"name": name, **params},
    )

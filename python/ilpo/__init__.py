"""ilpo from Python: the C++ environments as Gymnasium environments, and saved policies.

    import ilpo
    env = ilpo.make("CartPole-v1")                      # a gymnasium.Env (when importable)
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(1)
    envs = ilpo.make_vec("CartPole-v1", num_envs=16)    # Gymnasium's vector API, C++ threads
    policy = ilpo.load_policy("runs/cp/seed_0")         # any method's saved policy
    actions = policy.act(obs_batch)

Bad input raises ValueError (unknown env, parameter or value; a damaged or unfitting checkpoint)
or FileNotFoundError (no such checkpoint), with the command line's one-line messages.
"""
import os as _os

from ilpo import _ilpo
from ilpo._gymnasium import HAVE_GYMNASIUM
from ilpo.env import IlpoEnv
from ilpo.registry import envs
from ilpo.vector_env import IlpoVectorEnv

__all__ = ["make", "make_vec", "envs", "load_policy", "IlpoEnv", "IlpoVectorEnv", "HAVE_GYMNASIUM"]


def make(name, render_mode=None, **params):
    """The registered environment `name` with its parameters (e.g. CoinRun's resolution=64,
    num_levels=1; any env's max_episode_steps) as a Gymnasium Env."""
    return IlpoEnv(name, render_mode=render_mode, **params)


def make_vec(name, num_envs, *, num_threads=1, copy=True, **params):
    """num_envs copies of `name` as a Gymnasium vector env, stepped by the C++ VectorEnv with
    `num_threads` worker threads (1: the calling thread steps them all, the fastest on a
    machine without idle cores)."""
    return IlpoVectorEnv(name, num_envs, num_threads=num_threads, copy=copy, **params)


def load_policy(path, device="cpu"):
    """The policy saved by `ilpo run` at `path` (ilpo_step2.pt, bc.pt, bco.pt, lapo.pt, or a
    run's seed_S directory): `act(obs_batch)` returns its greedy actions, as `ilpo eval` plays
    them; method, observation_shape, observation_dtype and num_actions describe it."""
    return _ilpo.load_policy(_os.fspath(path), device)

"""N copies of one C++ environment as a Gymnasium vector env (ilpo.make_vec).

Autoreset is the C++ VectorEnv's, Gymnasium's AutoresetMode.SAME_STEP: when copy i's episode
ends in a step, that step's reward, terminated and truncated are the ending step's, the returned
observation of copy i is already the first of its next episode (reset without a seed, continuing
copy i's stream), and info holds the ended episode:

    info["final_obs"][i]   its last observation (an object array, None for copies that go on)
    info["_final_obs"]     which copies ended; info["final_info"] is {} with the same mask
    info["episode"]        {"r": returns, "l": lengths, "_r": mask, "_l": mask}, as Gymnasium's
                           RecordEpisodeStatistics reports them (without "t"); info["_episode"]

info is {} on steps where no copy ended. reset(seed=s) resets copy i with seed s + i.
"""
import numpy as np

from ilpo import _gymnasium as gym
from ilpo import _ilpo
from ilpo._seeds import check_seed, fresh_seed, param_values
from ilpo.registry import env_spec


class IlpoVectorEnv(gym.VectorEnvBase):
    """num_envs copies of a registered C++ environment stepped in one call, with the GIL released.

    copy=True (Gymnasium's default) returns new observation arrays; copy=False returns a view of
    the C++ batch buffer, overwritten by the next step (no allocation per step).
    """

    def __init__(self, name, num_envs, *, num_threads=1, copy=True, **params):
        params = param_values(params)
        spec = _ilpo.spec(name, params)
        if isinstance(num_envs, bool) or not isinstance(num_envs, (int, np.integer)) or num_envs < 1:
            raise ValueError("num_envs must be an int >= 1, got %r" % (num_envs,))
        num_envs = int(num_envs)
        # One thread by default: on the 2-core machine this was measured on, waking a second
        # thread cost more than it saved for every env, CoinRun's 128-pixel frames included
        # (docs/python.md). Machines with idle cores pass more.
        threads = int(num_threads)
        self._venv = _ilpo.VectorEnv(name, params, num_envs, threads)
        self.num_envs = num_envs
        self.num_threads = threads
        self.copy = copy
        self.single_observation_space = gym.box_for(spec)
        self.single_action_space = gym.Discrete(spec["num_actions"])
        self.observation_space = gym.batch_space(self.single_observation_space, num_envs)
        self.action_space = gym.batch_space(self.single_action_space, num_envs)
        self.metadata = {"autoreset_mode": gym.SAME_STEP, "render_modes": []}
        self.render_mode = None
        self.spec = env_spec(name, params, spec)
        self.closed = False
        self._seeded = False

    def _open(self):
        if self._venv is None:
            raise RuntimeError("%s x %d: the vector env is closed" % (self.spec.id, self.num_envs))
        return self._venv

    def reset(self, *, seed=None, options=None):
        self._open()
        seed = check_seed(seed)
        if seed is not None:
            self._np_random = np.random.default_rng(seed)
        if seed is None and not self._seeded:
            seed = fresh_seed(self.np_random)
        self._seeded = True
        return self._venv.reset(seed, self.copy), {}

    def step(self, actions):
        obs, rewards, terminated, truncated, any_done = self._open().step(actions, self.copy)
        return obs, rewards, terminated, truncated, self._ended(terminated | truncated) if any_done else {}

    def _ended(self, done):
        indices, finals, returns, lengths = self._venv.ended()
        final_obs = np.full(self.num_envs, None, dtype=object)
        for j, i in enumerate(indices.tolist()):
            final_obs[i] = finals[j]
        # One mask for every key: the copies that ended (Gymnasium builds one per key, equal).
        return {
            "final_obs": final_obs, "_final_obs": done,
            "final_info": {}, "_final_info": done,
            "episode": {"r": returns, "l": lengths, "_r": done, "_l": done},
            "_episode": done,
        }

    def close(self, **kwargs):
        self._venv = None  # joins the worker threads
        self.closed = True

    def __repr__(self):
        return "<IlpoVectorEnv %s x %d>" % (self.spec.id, self.num_envs)

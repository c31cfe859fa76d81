"""One C++ environment as a Gymnasium Env (ilpo.make)."""
import numpy as np

from ilpo import _gymnasium as gym
from ilpo import _ilpo
from ilpo._seeds import check_seed, fresh_seed, param_values
from ilpo.registry import env_spec


class IlpoEnv(gym.EnvBase):
    """A registered C++ environment through Gymnasium's Env API.

    reset(seed=None, options=None) -> (obs, info); step(action) -> (obs, reward, terminated,
    truncated, info); observations are new numpy arrays of the declared dtype and shape. The time
    limit is the C++ env's own (the spec's max_episode_steps): the step that reaches it is
    truncated, a terminating step is only terminated. render() returns the current frame (an
    H x W x 3 uint8 array) for image environments (render_mode="rgb_array").
    """

    # Gymnasium's make() reads the class's metadata before building; each instance narrows it.
    metadata = {"render_modes": ["rgb_array"], "render_fps": 15}

    def __init__(self, name, render_mode=None, **params):
        params = param_values(params)
        self._env = _ilpo.Env(name, params)
        spec = self._env.spec
        self._images = spec["low"] is None
        self.metadata = {"render_modes": ["rgb_array"] if self._images else [],
                         "render_fps": 15 if self._images else None}
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError("%s: render_mode %r is not supported (supported: %s)"
                             % (name, render_mode, self.metadata["render_modes"] or "none"))
        self.render_mode = render_mode
        self.observation_space = gym.box_for(spec)
        self.action_space = gym.Discrete(spec["num_actions"])
        self.spec = env_spec(name, params, spec)
        self._seeded = False

    def reset(self, *, seed=None, options=None):
        seed = check_seed(seed)
        super().reset(seed=seed)
        if seed is None and not self._seeded:
            seed = fresh_seed(self.np_random)
        self._seeded = True
        return self._env.reset(seed), {}

    def step(self, action):
        return self._env.step(action)

    def render(self):
        """The current frame (images), or None: the classic-control envs do not draw."""
        if self.render_mode is None or not self._images:
            return None
        return self._env.observation()

    def close(self):
        super().close()

    # Beyond Gymnasium's API: the simulator's state, for replaying recorded trajectories.
    def get_state(self):
        """The full simulator state (float64), where the env has a flat one."""
        return self._env.state()

    def set_state(self, state, elapsed_steps=0):
        """Sets the state and the step count that drives the time limit; returns the observation."""
        return self._env.set_state(np.asarray(state, dtype=np.float64).tolist(), int(elapsed_steps))

    @property
    def elapsed_steps(self):
        return self._env.elapsed_steps

    def __repr__(self):
        return "<IlpoEnv %s>" % self.spec.id

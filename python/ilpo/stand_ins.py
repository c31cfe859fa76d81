"""Light stand-ins for the parts of Gymnasium that ilpo's environments use, for where Gymnasium
is not installed: the spaces Box, Discrete and MultiDiscrete (shape, dtype, low/high or n,
sample, contains, seed), EnvSpec, the Env and VectorEnv bases (np_random, unwrapped, close,
context manager) and batch_space. Same attribute names and behaviour as Gymnasium's for what is
here; no more.
"""
import numpy as np


class Space:
    def __init__(self, shape, dtype, seed=None):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self._np_random = None
        if seed is not None:
            self.seed(seed)

    @property
    def np_random(self):
        if self._np_random is None:
            self.seed()
        return self._np_random

    def seed(self, seed=None):
        self._np_random = np.random.default_rng(seed)
        return [seed]

    def __contains__(self, x):
        return self.contains(x)


class Box(Space):
    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        dtype = np.dtype(dtype)
        if shape is None:
            shape = np.shape(low) if np.ndim(low) else np.shape(high)
        self.low = np.broadcast_to(np.asarray(low, dtype=dtype), shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=dtype), shape).copy()
        super().__init__(shape, dtype, seed)

    def contains(self, x):
        if not isinstance(x, np.ndarray):
            try:
                x = np.asarray(x, dtype=self.dtype)
            except (ValueError, TypeError):
                return False
        return bool(
            np.can_cast(x.dtype, self.dtype)
            and x.shape == self.shape
            and np.all(x >= self.low)
            and np.all(x <= self.high)
        )

    def sample(self):
        # Gymnasium's rule: uniform where both bounds are finite, else a normal or shifted
        # exponential towards the finite side.
        low = self.low.astype(np.float64)
        high = self.high.astype(np.float64)
        rng = self.np_random
        out = np.empty(self.shape)
        both = np.isfinite(low) & np.isfinite(high)
        out[both] = rng.uniform(low[both], high[both] + (self.dtype.kind in "ui"))
        below = np.isfinite(low) & ~np.isfinite(high)
        above = ~np.isfinite(low) & np.isfinite(high)
        neither = ~np.isfinite(low) & ~np.isfinite(high)
        out[below] = low[below] + rng.exponential(size=below.sum())
        out[above] = high[above] - rng.exponential(size=above.sum())
        out[neither] = rng.normal(size=neither.sum())
        if self.dtype.kind in "ui":
            out = np.floor(out)
        return np.clip(out, low, high).astype(self.dtype)

    def __eq__(self, other):
        return (
            isinstance(other, Box)
            and self.shape == other.shape
            and self.dtype == other.dtype
            and np.array_equal(self.low, other.low)
            and np.array_equal(self.high, other.high)
        )

    def __repr__(self):
        return "Box(%s, %s, %s, %s)" % (self.low.min(), self.high.max(), self.shape, self.dtype)


class Discrete(Space):
    def __init__(self, n, seed=None, start=0):
        self.n = np.int64(n)
        self.start = np.int64(start)
        super().__init__((), np.int64, seed)

    def contains(self, x):
        if isinstance(x, (int, np.integer)) and not isinstance(x, bool):
            return bool(self.start <= x < self.start + self.n)
        if isinstance(x, np.ndarray) and x.shape == () and x.dtype.kind in "iu":
            return bool(self.start <= x < self.start + self.n)
        return False

    def sample(self):
        return np.int64(self.start + self.np_random.integers(self.n))

    def __eq__(self, other):
        return isinstance(other, Discrete) and self.n == other.n and self.start == other.start

    def __repr__(self):
        return "Discrete(%d)" % self.n


class MultiDiscrete(Space):
    def __init__(self, nvec, dtype=np.int64, seed=None):
        self.nvec = np.asarray(nvec, dtype=dtype)
        super().__init__(self.nvec.shape, dtype, seed)

    def contains(self, x):
        x = np.asarray(x)
        return bool(x.shape == self.shape and x.dtype.kind in "iu" and np.all((0 <= x) & (x < self.nvec)))

    def sample(self):
        return (self.np_random.random(self.nvec.shape) * self.nvec).astype(self.dtype)

    def __eq__(self, other):
        return isinstance(other, MultiDiscrete) and np.array_equal(self.nvec, other.nvec)

    def __repr__(self):
        return "MultiDiscrete(%s)" % self.nvec


def batch_space(space, n):
    """n copies of `space` as one space, as gymnasium.vector.utils.batch_space builds it."""
    if isinstance(space, Box):
        return Box(np.stack([space.low] * n), np.stack([space.high] * n), dtype=space.dtype)
    if isinstance(space, Discrete):
        return MultiDiscrete(np.full(n, space.n, dtype=space.dtype))
    raise TypeError("batch_space: %r" % (space,))


class EnvSpec:
    """The fields of gymnasium.envs.registration.EnvSpec that ilpo fills."""

    def __init__(self, id, entry_point=None, reward_threshold=None, nondeterministic=False,
                 max_episode_steps=None, kwargs=None, **_):
        self.id = id
        self.entry_point = entry_point
        self.reward_threshold = reward_threshold
        self.nondeterministic = nondeterministic
        self.max_episode_steps = max_episode_steps
        self.kwargs = dict(kwargs or {})

    def make(self, **kwargs):
        import ilpo

        return ilpo.make(**{**self.kwargs, **kwargs})

    def __repr__(self):
        return "EnvSpec(id=%r, max_episode_steps=%r)" % (self.id, self.max_episode_steps)


class _Closable:
    closed = False

    def close(self):
        self.closed = True

    @property
    def unwrapped(self):
        return self

    def __enter__(self):
        return self

    def __exit__(self, *args):
        self.close()
        return False


class EnvBase(_Closable):
    """gymnasium.Env's seeding contract: reset(seed=s) re-seeds np_random."""

    metadata = {"render_modes": []}
    render_mode = None
    spec = None
    _np_random = None

    @property
    def np_random(self):
        if self._np_random is None:
            self._np_random = np.random.default_rng()
        return self._np_random

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            self._np_random = np.random.default_rng(seed)


class VectorEnvBase(EnvBase):
    """gymnasium.vector.VectorEnv's attributes (num_envs, single_*_space) are set by subclasses."""

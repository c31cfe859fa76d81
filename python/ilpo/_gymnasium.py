"""Gymnasium when it is importable, else the stand-ins of this package.

Everything Gymnasium-facing in ilpo goes through here, so `ilpo.make` returns a real
`gymnasium.Env` (with real `gymnasium.spaces`) wherever Gymnasium is installed, and objects with
the same attributes and methods where it is not: ilpo itself never needs Gymnasium.
"""
import numpy as np

try:
    import gymnasium
    from gymnasium import spaces as _spaces
    from gymnasium.envs.registration import EnvSpec
    from gymnasium.vector import AutoresetMode as _AutoresetMode
    from gymnasium.vector.utils import batch_space

    HAVE_GYMNASIUM = True
    EnvBase = gymnasium.Env
    VectorEnvBase = gymnasium.vector.VectorEnv
    Box, Discrete, MultiDiscrete = _spaces.Box, _spaces.Discrete, _spaces.MultiDiscrete
    SAME_STEP = _AutoresetMode.SAME_STEP
except Exception:  # ImportError, or a Gymnasium too old for this API (AutoresetMode: 1.1)
    HAVE_GYMNASIUM = False
    from ilpo.stand_ins import (  # noqa: F401  (re-exported)
        Box,
        Discrete,
        EnvBase,
        EnvSpec,
        MultiDiscrete,
        VectorEnvBase,
        batch_space,
    )

    SAME_STEP = "SameStep"  # the value of gymnasium.vector.AutoresetMode.SAME_STEP


def box_for(spec):
    """The observation space of an `_ilpo` spec dict."""
    dtype = np.dtype(spec["dtype"])
    if spec["low"] is None:  # images: every byte
        return Box(low=0, high=255, shape=tuple(spec["shape"]), dtype=dtype)
    return Box(low=spec["low"], high=spec["high"], dtype=dtype)

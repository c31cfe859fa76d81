"""Seeds as Gymnasium takes them, checked once for the single and the vector envs."""
import numpy as np

_MAX_SEED = 2**64 - 1


def check_seed(seed):
    """None or an int in [0, 2**64): ValueError otherwise (the C++ side seeds with a uint64)."""
    if seed is None:
        return None
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not 0 <= seed <= _MAX_SEED:
        raise ValueError("seed must be None or an int in [0, 2**64), got %r" % (seed,))
    return int(seed)


def fresh_seed(np_random):
    """A seed for the C++ env's first reset without one, from the env's np_random (which
    Gymnasium seeds from the OS's entropy): a C++ env left unseeded would replay one fixed stream."""
    return int(np_random.integers(2**63))


def param_values(params):
    """Keyword arguments for the C++ registry; os.PathLike and numpy scalars as plain values."""
    return {str(k): (v.item() if isinstance(v, np.generic) else v) for k, v in params.items()}

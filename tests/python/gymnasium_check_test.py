"""Gymnasium's own checker on every registered environment through the bridge:
gymnasium.utils.env_checker.check_env on ilpo.make(name) (and, through spec.make, on the
render mode of the image envs), with Gymnasium's warnings turned into failures except the ones
about unbounded Box spaces, which describe Gymnasium's own classic-control spaces too.

Needs Gymnasium: installed, or its source in one of the ':'-separated folders of ILPO_MINARI_REF
(the variable the Minari test reads, docs/datasets.md), put first on sys.path. Without it the
test exits 77, which CTest reports as skipped (SKIP_RETURN_CODE), never as passed.
"""
import os
import sys
import warnings

SKIP = 77

for folder in reversed([p for p in os.environ.get("ILPO_MINARI_REF", "").split(":") if p]):
    sys.path.insert(0, folder)
try:
    import gymnasium
    from gymnasium.utils.env_checker import check_env
    from gymnasium.vector import AutoresetMode  # noqa: F401  (1.1 or later: what ilpo targets)
except Exception as e:
    print("SKIPPED: Gymnasium is not importable (%s: %s); set ILPO_MINARI_REF to the folder "
          "holding its source to run this test" % (type(e).__name__, e))
    sys.exit(SKIP)

import numpy as np  # noqa: E402

import ilpo  # noqa: E402

if not ilpo.HAVE_GYMNASIUM:
    print("FAILED: gymnasium imports here but ilpo did not pick it up")
    sys.exit(1)

TOLERATED = ("infinity",)  # "A Box observation space maximum value is infinity. ..."
failures = 0
for entry in ilpo.envs():
    name = entry["name"]
    params = {"resolution": 64} if name == "CoinRun" else {}
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            env = ilpo.make(name, **params)
            if not isinstance(env, gymnasium.Env):
                raise AssertionError("not a gymnasium.Env: %r" % type(env))
            if not isinstance(env.observation_space, gymnasium.spaces.Box):
                raise AssertionError("observation_space %r" % env.observation_space)
            check_env(env)
            venv = ilpo.make_vec(name, 2, **params)
            if not isinstance(venv, gymnasium.vector.VectorEnv):
                raise AssertionError("make_vec: not a gymnasium.vector.VectorEnv")
            obs, _ = venv.reset(seed=0)
            if obs not in venv.observation_space:
                raise AssertionError("make_vec: reset's observations outside observation_space")
            obs, *_ = venv.step(venv.action_space.sample())
            if obs not in venv.observation_space:
                raise AssertionError("make_vec: step's observations outside observation_space")
        except Exception as e:
            failures += 1
            print("FAILED %s: %s: %s" % (name, type(e).__name__, e))
            continue
    unexpected = [str(w.message) for w in caught
                  if not any(t in str(w.message) for t in TOLERATED)]
    if unexpected:
        failures += 1
        print("FAILED %s: check_env warned: %s" % (name, "; ".join(unexpected)))
    else:
        print("ok %s: check_env passed (%d tolerated warnings)" % (name, len(caught)))
print("%d passed, %d failed" % (len(ilpo.envs()) - failures, failures))
sys.exit(1 if failures else 0)

"""The Python bridge (python/, `import ilpo`) against the C++ side it wraps.

Usage: bridge_test.py ILPO_BINARY [unittest arguments]
Run by CTest (tests/CMakeLists.txt) with PYTHONPATH naming build/python; exits 77 (skipped)
where Python lacks numpy or matplotlib. Each check takes a
second or less: reference trajectories (tests/data/*.csv) through ilpo.make, the vector env's
same-step autoreset against single envs stepped by the C++ VectorEnv's rule, a CoinRun frame
against the PNG `ilpo envs render` writes, a BC policy trained by `ilpo run` acting through
ilpo.load_policy for the same return as `ilpo eval`, and every bad input's exception.
"""
import csv
import os
import re
import subprocess
import sys
import tempfile
import unittest

try:
    import matplotlib.image  # reads the PNG `ilpo envs render` writes
    import numpy as np
except ImportError as e:  # like the project's other Python tests: skipped, never passed
    print("SKIPPED: %s lacks %s (Debian: python3-numpy python3-matplotlib)" % (sys.executable, e.name))
    sys.exit(77)

import ilpo  # noqa: E402

ILPO = sys.argv.pop(1) if len(sys.argv) > 1 else "build/ilpo"
DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data")
CONFIG = os.path.join(DATA, "..", "..", "configs", "cartpole_ilpo.yaml")
GOLDEN = {"CartPole-v1": "cartpole-v1.csv", "Acrobot-v1": "acrobot-v1.csv",
          "MountainCar-v0": "mountaincar-v0.csv"}


def run_ilpo(*args, status=0):
    r = subprocess.run([ILPO, *args], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if status is not None and r.returncode != status:
        raise AssertionError("ilpo %s exited %d:\n%s" % (" ".join(args), r.returncode, r.stdout))
    return r.stdout


def episodes(path):
    """The reference CSV's rows grouped by episode, as float arrays by column prefix."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    by_episode = {}
    for row in rows:
        by_episode.setdefault(int(row["episode"]), []).append(row)
    for ep, ep_rows in sorted(by_episode.items()):
        def cols(prefix):
            names = sorted((k for k in ep_rows[0] if re.fullmatch(prefix + r"\d+", k)),
                           key=lambda k: int(k[len(prefix):]))
            return np.array([[float(r[k]) for k in names] for r in ep_rows])
        yield ep, {"state": cols("state"), "next_state": cols("next_state"),
                   "next_obs": cols("next_obs"), "action": [int(r["action"]) for r in ep_rows],
                   "reward": [float(r["reward"]) for r in ep_rows],
                   "terminated": [r["terminated"] == "1" for r in ep_rows],
                   "truncated": [r["truncated"] == "1" for r in ep_rows]}


def scaled_error(ours, reference):
    """Absolute below 1, relative above (envs/golden_replay.h's rule)."""
    return np.max(np.abs(ours - reference) / np.maximum(1.0, np.abs(reference)))


class GoldenTrajectories(unittest.TestCase):
    def replay(self, name, file):
        env = ilpo.make(name)
        for ep, t in episodes(os.path.join(DATA, file)):
            with self.subTest(env=name, episode=ep):
                obs, info = env.reset(seed=ep)
                self.assertEqual((obs.dtype, obs.shape), (np.float32, env.observation_space.shape))
                for k, action in enumerate(t["action"]):
                    env.set_state(t["state"][k], k)
                    obs, reward, terminated, truncated, info = env.step(action)
                    self.assertEqual(obs.dtype, np.float32)
                    self.assertLess(scaled_error(obs.astype(np.float64), t["next_obs"][k]), 2.5e-7)
                    self.assertLess(scaled_error(env.get_state(), t["next_state"][k]), 1e-9)
                    self.assertEqual((reward, terminated, truncated),
                                     (t["reward"][k], t["terminated"][k], t["truncated"][k]))
                    self.assertIsInstance(terminated, bool)
                    self.assertEqual(info, {})

    def test_reference_rows_through_the_bridge(self):
        # The reference's own protocol (tests/data/golden_README.md), as envs/golden_replay.h
        # follows it: each row's state is set, its action applied. Not one set_state per episode:
        # a last-bit difference in libm's sin/cos grows in the pole's chaos (CartPole's long
        # episodes part from the recording after some 400 steps). Nor a seeded reset: Gymnasium
        # draws the first state from numpy's generator, ilpo from its own.
        for name, file in GOLDEN.items():
            self.replay(name, file)

    def test_truncation_at_the_time_limit(self):
        env = ilpo.make("MountainCar-v0", max_episode_steps=7)
        self.assertEqual(env.spec.max_episode_steps, 7)
        env.reset(seed=0)
        flags = [env.step(1)[3] for _ in range(7)]
        self.assertEqual(flags, [False] * 6 + [True])

    def test_seeded_resets_repeat(self):
        env = ilpo.make("Acrobot-v1")
        a, _ = env.reset(seed=3)
        b, _ = env.reset()
        c, _ = env.reset(seed=3)
        d, _ = env.reset()
        np.testing.assert_array_equal(a, c)
        np.testing.assert_array_equal(b, d)
        self.assertFalse(np.array_equal(a, b))
        self.assertIn(a, env.observation_space)


class VectorAutoreset(unittest.TestCase):
    def replay_by_hand(self, name, n, seed, actions):
        """The C++ VectorEnv's rule with single envs: copy i reset with seed + i; an ending step
        reports its own reward and flags, its last observation goes to final_obs, and the copy
        restarts at once without a seed."""
        envs = [ilpo.make(name) for _ in range(n)]
        obs = np.stack([e.reset(seed=seed + i)[0] for i, e in enumerate(envs)])
        steps = [(obs, None)]
        returns = [0.0] * n
        for a in actions:
            out, finals = [], {}
            for i, e in enumerate(envs):
                o, r, te, tr, _ = e.step(int(a[i]))
                returns[i] += r
                if te or tr:
                    finals[i] = (o, returns[i], e.elapsed_steps, te, tr)
                    returns[i] = 0.0
                    o, _ = e.reset()
                out.append(o)
            steps.append((np.stack(out), finals))
        return steps

    def test_same_step_autoreset_matches_the_single_envs(self):
        rng = np.random.default_rng(0)
        n = 5
        actions = rng.integers(0, 2, size=(120, n))
        expected = self.replay_by_hand("CartPole-v1", n, 11, actions)
        for threads in (1, 2):
            with self.subTest(num_threads=threads):
                venv = ilpo.make_vec("CartPole-v1", n, num_threads=threads)
                self.assertEqual(venv.metadata["autoreset_mode"], ilpo._gymnasium.SAME_STEP)
                obs, info = venv.reset(seed=11)
                np.testing.assert_array_equal(obs, expected[0][0])
                self.assertIn(obs, venv.observation_space)
                ended = 0
                for t, a in enumerate(actions):
                    obs, rewards, terminated, truncated, info = venv.step(a)
                    want_obs, finals = expected[t + 1]
                    np.testing.assert_array_equal(obs, want_obs)
                    self.assertEqual((rewards.dtype, terminated.dtype), (np.float64, np.bool_))
                    done = terminated | truncated
                    self.assertEqual(sorted(np.flatnonzero(done)), sorted(finals))
                    if not finals:
                        self.assertEqual(info, {})
                        continue
                    ended += len(finals)
                    np.testing.assert_array_equal(info["_final_obs"], done)
                    for i, (o, ret, length, te, tr) in finals.items():
                        np.testing.assert_array_equal(info["final_obs"][i], o)
                        self.assertEqual(info["episode"]["r"][i], ret)
                        self.assertEqual(info["episode"]["l"][i], length)
                        self.assertEqual((terminated[i], truncated[i]), (te, tr))
                    self.assertTrue(all(info["final_obs"][i] is None for i in np.flatnonzero(~done)))
                self.assertGreater(ended, 10)

    def test_copy_false_hands_out_the_buffer(self):
        venv = ilpo.make_vec("Acrobot-v1", 3, copy=False)
        obs, _ = venv.reset(seed=0)
        kept = obs.copy()
        venv.step(np.zeros(3, dtype=np.int64))
        self.assertFalse(np.array_equal(obs, kept))  # overwritten in place
        copying = ilpo.make_vec("Acrobot-v1", 3)
        obs, _ = copying.reset(seed=0)
        kept = obs.copy()
        copying.step([0, 0, 0])
        np.testing.assert_array_equal(obs, kept)

    def test_spaces(self):
        venv = ilpo.make_vec("CoinRun", 2, resolution=64)
        self.assertEqual(venv.single_observation_space.shape, (64, 64, 3))
        self.assertEqual(venv.observation_space.shape, (2, 64, 64, 3))
        self.assertEqual(venv.single_action_space.n, 7)
        self.assertEqual(tuple(venv.action_space.nvec), (7, 7))
        obs, _ = venv.reset(seed=1)
        self.assertEqual((obs.dtype, obs.shape), (np.uint8, (2, 64, 64, 3)))
        venv.close()


class CoinRunFrames(unittest.TestCase):
    def test_frame_equals_the_rendered_png(self):
        with tempfile.TemporaryDirectory() as tmp:
            png = os.path.join(tmp, "frame.png")
            run_ilpo("envs", "render", "--env", "CoinRun", "--env-param", "resolution=64",
                     "--level", "12", "--seed", "3", "--out", png)
            expected = np.round(matplotlib.image.imread(png)[..., :3] * 255).astype(np.uint8)
        env = ilpo.make("CoinRun", resolution=64, start_level=12, num_levels=1,
                        render_mode="rgb_array")
        obs, _ = env.reset(seed=3)
        frame = env.render()
        self.assertEqual((frame.dtype, frame.shape), (np.uint8, (64, 64, 3)))
        np.testing.assert_array_equal(frame, expected)
        np.testing.assert_array_equal(obs, expected)
        self.assertIn(obs, env.observation_space)


class SavedPolicies(unittest.TestCase):
    def test_bc_policy_reproduces_ilpo_eval(self):
        with tempfile.TemporaryDirectory() as tmp:
            run_ilpo("run", CONFIG, "--set", "method=bc", "--set", "bc.epochs=3", "--set",
                     "demos.generate.steps=3000", "--set", "demos.cache_dir=" + tmp + "/demos",
                     "--set", "schedule.interactions=0", "--out", tmp + "/run")
            seed_dir = os.path.join(tmp, "run", "seed_0")
            printed = run_ilpo("eval", seed_dir, "--env", "CartPole-v1", "--episodes", "6",
                               "--seed", "40")
            expected = float(re.search(r"return (-?[0-9.]+) ±", printed).group(1))
            for path in (seed_dir, os.path.join(seed_dir, "bc.pt")):
                policy = ilpo.load_policy(path)
                self.assertEqual((policy.method, policy.num_actions), ("bc", 2))
                self.assertEqual(policy.observation_shape, (4,))
                # `ilpo eval`'s episodes: one copy per episode, copy i reset with seed + i,
                # each counted for its first episode only.
                venv = ilpo.make_vec("CartPole-v1", 6)
                obs, _ = venv.reset(seed=40)
                returns, live = np.zeros(6), np.ones(6, dtype=bool)
                while live.any():
                    obs, rewards, terminated, truncated, _ = venv.step(policy.act(obs))
                    returns += rewards * live
                    live &= ~(terminated | truncated)
                self.assertEqual("%.2f" % returns.mean(), "%.2f" % expected)
                self.assertIsInstance(policy.act(obs[0]), int)
            with self.assertRaises(ValueError) as e:
                policy.act(np.zeros((3, 5), dtype=np.float32))
            self.assertIn("observations of shape [3, 5]", str(e.exception))
            with self.assertRaises(ValueError):
                policy.act(np.zeros((3, 5)))  # float64 of the wrong shape: converted, then refused


class BadInput(unittest.TestCase):
    def assert_cli_message(self, exception, *cli_args):
        """The exception's message is the one line the command line prints for the same input."""
        printed = run_ilpo(*cli_args, status=2)
        self.assertIn(str(exception), printed)

    def test_environments(self):
        with self.assertRaises(ValueError) as e:
            ilpo.make("CartPoel-v1")
        self.assert_cli_message(e.exception, "envs", "render", "--env", "CartPoel-v1", "--out", "x.png")
        self.assertIn("unknown environment 'CartPoel-v1'", str(e.exception))
        with self.assertRaises(ValueError) as e:
            ilpo.make("CoinRun", resolution="big")
        self.assert_cli_message(e.exception, "envs", "render", "--env", "CoinRun", "--env-param",
                                "resolution=big", "--out", "x.png")
        with self.assertRaises(ValueError):
            ilpo.make("CartPole-v1", gravity=3)
        with self.assertRaises(ValueError):
            ilpo.make_vec("Nope", 2)
        with self.assertRaises(ValueError):
            ilpo.make_vec("CartPole-v1", 0)
        with self.assertRaises(ValueError):
            ilpo.make("CartPole-v1", render_mode="rgb_array")

    def test_steps_and_seeds(self):
        env = ilpo.make("CartPole-v1")
        with self.assertRaises(RuntimeError):
            env.step(0)  # before reset
        env.reset(seed=0)
        for bad in (2, -1):
            with self.assertRaises(ValueError):
                env.step(bad)
        with self.assertRaises(TypeError):
            env.step(0.5)
        for bad in (-1, 2**64, 1.5, "1"):
            with self.assertRaises(ValueError):
                env.reset(seed=bad)
        venv = ilpo.make_vec("CartPole-v1", 3)
        venv.reset(seed=0)
        for bad in ([0, 1], [0, 1, 2], [[0, 1, 0]]):
            with self.assertRaises(ValueError):
                venv.step(bad)
        with self.assertRaises(ValueError):
            venv.reset(seed=-3)
        venv.close()
        with self.assertRaises(RuntimeError):
            venv.step([0, 0, 0])

    def test_checkpoints(self):
        with tempfile.TemporaryDirectory() as tmp:
            missing = os.path.join(tmp, "nothing.pt")
            with self.assertRaises(FileNotFoundError) as e:
                ilpo.load_policy(missing)
            self.assert_cli_message(e.exception, "eval", missing, "--env", "CartPole-v1")
            with self.assertRaises(FileNotFoundError) as e:
                ilpo.load_policy(tmp)  # a directory without a policy
            self.assert_cli_message(e.exception, "eval", tmp, "--env", "CartPole-v1")
            not_one = os.path.join(tmp, "bc.pt")
            with open(not_one, "w") as f:
                f.write("not a checkpoint")
            with self.assertRaises(ValueError) as e:
                ilpo.load_policy(not_one)
            self.assert_cli_message(e.exception, "eval", not_one, "--env", "CartPole-v1")


class Registry(unittest.TestCase):
    def test_envs_lists_the_registry(self):
        listed = {e["name"]: e for e in ilpo.envs()}
        self.assertLessEqual({"CartPole-v0", "CartPole-v1", "Acrobot-v1", "MountainCar-v0",
                              "CoinRun"}, set(listed))
        self.assertEqual(listed["CartPole-v1"]["spec"]["max_episode_steps"], 500)
        self.assertEqual(listed["CartPole-v1"]["spec"]["reward_threshold"], 475.0)
        self.assertIn("resolution", [p["name"] for p in listed["CoinRun"]["params"]])
        self.assertIn("max_episode_steps", [p["name"] for p in listed["CartPole-v1"]["params"]])

    def test_spec_makes_the_same_env(self):
        env = ilpo.make("CoinRun", resolution=64, num_levels=3)
        self.assertEqual(env.spec.id, "CoinRun")
        self.assertEqual(env.spec.max_episode_steps, 1000)
        again = env.spec.make()
        np.testing.assert_array_equal(again.unwrapped.reset(seed=5)[0], env.reset(seed=5)[0])


if __name__ == "__main__":
    unittest.main(verbosity=2)

"""The CoinRun diagnostic scripts on the 2018 game's rules: scripts/action_identifiability.py on
a real dataset, scripts/constant_policy_returns.py, scripts/coinrun_original_oracle.py on real
step-1 models, and a held-out stream of scripts/coinrun_original_tables.sh from those models.

Usage: coinrun_scripts_test.py ILPO_BINARY [unittest arguments]
Run by CTest (tests/CMakeLists.txt) with PYTHONPATH naming build/python; exits 77 (skipped)
where Python lacks numpy or h5py. `ilpo collect` records 300 planner steps on the easy level of
configs/paper/coinrun_original_cpu.yaml; the script replays them and measures what one step's
frames tell about the action.
"""
import glob
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

try:
    import h5py  # noqa: F401  (the script reads the dataset with it)
    import numpy  # noqa: F401
except ImportError as e:
    print("SKIPPED: %s lacks %s (Debian: python3-numpy python3-h5py)" % (sys.executable, e.name))
    sys.exit(77)

ILPO = sys.argv.pop(1) if len(sys.argv) > 1 else "build/ilpo"
SCRIPTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts")
SCRIPT = os.path.join(SCRIPTS, "action_identifiability.py")
PARAMS = ["rules=coinrun2018", "action_set=original", "resolution=64", "num_levels=1"]


def run(args):
    return subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def script(dataset, level):
    args = [sys.executable, SCRIPT, dataset, "--env", "CoinRun"]
    for p in PARAMS + ["start_level=%d" % level]:
        args += ["--env-param", p]
    return run(args)


class ActionIdentifiability(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dataset = os.path.join(cls.tmp.name, "easy")
        r = run([ILPO, "collect", "--env", "CoinRun", "--env-param", ",".join(PARAMS + ["start_level=2"]),
                 "--expert", "planner", "--steps", "300", "--clean-episodes", "0",
                 "--random-episodes", "0", "--out", cls.dataset])
        if r.returncode != 0:
            raise AssertionError("ilpo collect failed:\n" + r.stdout)

    def test_the_jump_charge_is_invisible_for_one_step(self):
        r = script(self.dataset, 2)
        self.assertEqual(r.returncode, 0, r.stdout)
        values = dict(re.findall(r"(unique|ceiling|chance) ([0-9.]+)", r.stdout))
        unique, ceiling, chance = (float(values[k]) for k in ("unique", "ceiling", "chance"))
        self.assertLessEqual(unique, ceiling)
        self.assertGreaterEqual(ceiling, chance)  # the guesser may always guess the commonest
        self.assertLess(ceiling, 1.0)
        # The 2018 game charges a jump while jump is held and fires it later, drawing the agent
        # crouched meanwhile, as it does while down is held: holding jump (3) and pressing down
        # (6) give the same next frame in nearly every state, but holding jump and doing
        # nothing (0) differ wherever the agent stands on something (in the air neither acts).
        # Without the crouch 0 = 3 held in 94% of these states.
        shares = dict(re.findall(r"(\d=\d) ([0-9.]+)", r.stdout))
        self.assertGreaterEqual(float(shares["3=6"]), 0.9)
        self.assertLessEqual(float(shares.get("0=3", 0.0)), 0.8)

    def test_a_dataset_of_another_level_is_refused(self):
        r = script(self.dataset, 2973)
        self.assertEqual(r.returncode, 2, r.stdout)
        self.assertIn("the replayed frame differs from the recorded one", r.stdout)
        self.assertEqual(len(r.stdout.strip().splitlines()), 1, r.stdout)

    def test_a_missing_dataset_is_refused(self):
        r = script(os.path.join(self.tmp.name, "none"), 2)
        self.assertEqual(r.returncode, 2, r.stdout)
        self.assertIn("no data/main_data.hdf5", r.stdout)


class ConstantPolicyReturns(unittest.TestCase):
    def returns(self, *extra):
        args = [sys.executable, os.path.join(SCRIPTS, "constant_policy_returns.py"), "--env",
                "CoinRun"]
        for p in PARAMS + ["start_level=2"]:
            args += ["--env-param", p]
        r = run(args + list(extra))
        self.assertEqual(r.returncode, 0, r.stdout)
        return {int(a): float(v) for a, v in re.findall(r"action (\d): mean return ([0-9.]+)",
                                                         r.stdout)}

    def test_the_papers_evaluation_lets_always_right_reach_the_easy_coin(self):
        # With 10% random actions a random release fires the jump that the one-tile step needs;
        # without them "always right" stops at the step's wall.
        paper = self.returns("--epsilon", "0.1", "--max-steps", "200")
        self.assertEqual(len(paper), 7)
        self.assertEqual(paper[1], 10.0)
        self.assertEqual(paper[0], 0.0)
        self.assertEqual(self.returns("--episodes", "1")[1], 0.0)

    def test_bad_arguments_are_refused(self):
        r = run([sys.executable, os.path.join(SCRIPTS, "constant_policy_returns.py"), "--env",
                 "CoinRun", "--epsilon", "2"])
        self.assertEqual(r.returncode, 2, r.stdout)
        self.assertIn("--epsilon in [0, 1]", r.stdout)


class HeldOutConfig(unittest.TestCase):
    def test_it_is_the_tables_config_with_the_papers_row_alone(self):
        """A held-out run differs from the tables' paper row only in its step-2 seed."""
        def shown(name):
            r = run([ILPO, "config", "show",
                     os.path.join(SCRIPTS, "..", "configs", "paper", name)])
            self.assertEqual(r.returncode, 0, r.stdout)
            return [line for line in r.stdout.splitlines() if not line.startswith("name: ")]
        tables = shown("coinrun_original_cpu.yaml")
        heldout = shown("coinrun_original_heldout_cpu.yaml")
        cases = [line for line in heldout if line.lstrip().startswith("- {method:")]
        self.assertEqual(cases, ["    - {method: ilpo, ilpo.act: argmax_latent}"])
        self.assertEqual([line for line in tables if not line.lstrip().startswith("- {method:")],
                         [line for line in heldout if line not in cases])
        self.assertIn(cases[0], tables)


class StepOneOracle(unittest.TestCase):
    """scripts/coinrun_original_oracle.py on real step-1 models of both levels: a one-epoch step 1
    from 600 demonstration steps, as scripts/coinrun_original_tables.sh trains them."""

    @classmethod
    def setUpClass(cls):
        try:
            import yaml  # noqa: F401  (the script reads each run's config.yaml with it)
        except ImportError:
            raise unittest.SkipTest("%s lacks yaml (Debian: python3-yaml)" % sys.executable)
        cls.tmp = tempfile.TemporaryDirectory()
        cls.out = os.path.join(cls.tmp.name, "out")
        r = run([ILPO, "sweep", os.path.join(SCRIPTS, "..", "configs", "paper",
                                             "coinrun_original_step1_cpu.yaml"), "--set",
                 "seeds=[0]", "--set", "demos.generate.steps=600", "--set", "ilpo.epochs=1",
                 "--set", "demos.cache_dir=" + os.path.join(cls.tmp.name, "demos"), "--jobs", "1",
                 "--out", os.path.join(cls.out, "step1", "m0")])
        if r.returncode != 0:
            raise AssertionError("ilpo sweep failed:\n" + r.stdout)

    def oracle(self, *extra):
        return run([sys.executable, os.path.join(SCRIPTS, "coinrun_original_oracle.py"), self.out,
                    "--ilpo", ILPO] + list(extra))

    def test_each_level_gets_both_rules_once(self):
        r = self.oracle("--max-steps", "3")
        self.assertEqual(r.returncode, 0, r.stdout)
        self.assertIn("2 oracle file(s) written", r.stdout)
        for level in ("2", "2973"):
            with open(os.path.join(self.out, "oracle", level, "m0.txt")) as f:
                text = f.read()
            # The header names the model relative to OUT, so a kept copy says nothing of this
            # machine.
            self.assertTrue(text.startswith("# step1/m0/runs/"), text)
            self.assertIn("start_level=%s" % level, text)
            self.assertIn("at most 3 steps", text)
            for rule in ("expected", "likeliest"):
                # 3 steps are too few to reach either coin (the planner needs 20 and 71).
                self.assertRegex(text, r"oracle \(%s\): return 0 after 3 steps \(stopped at "
                                 r"--max-steps\)\nactions: \d,\d,\d\n" % rule)
        again = self.oracle("--max-steps", "3")
        self.assertEqual(again.returncode, 0, again.stdout)
        self.assertIn("0 oracle file(s) written", again.stdout)

    def test_a_held_out_stream_reuses_the_models(self):
        """scripts/coinrun_original_tables.sh run --streams held-out --step1-from: the paper's
        step 2 alone with step-2 seed K + N from the earlier OUT's model K, nothing trained."""
        out = os.path.join(self.tmp.name, "heldout")
        before = sorted(glob.glob(os.path.join(self.out, "step1", "**"), recursive=True))
        r = run(["bash", os.path.join(SCRIPTS, "coinrun_original_tables.sh"), "run", out,
                 "--models", "1", "--streams", "held-out", "--step1-from", self.out,
                 "--rows-config", os.path.join(SCRIPTS, "..", "configs", "paper",
                                               "coinrun_original_heldout_cpu.yaml"),
                 "--jobs", "1", "--ilpo", ILPO, "--set", "demos.generate.steps=600",
                 "--set", "demos.cache_dir=" + os.path.join(self.tmp.name, "demos"),
                 "--set", "schedule.interactions=10", "--set", "schedule.eval_episodes=1"])
        self.assertEqual(r.returncode, 0, r.stdout)
        for level in ("2", "2973"):
            with open(os.path.join(out, "rows", level, "s1", "curves.csv")) as f:
                runs = {line.split(",")[0] for line in f.read().splitlines()[1:]}
            self.assertEqual(runs, {"CoinRun__ilpo__act-argmax_latent__s1"})
            with open(glob.glob(os.path.join(out, "rows", level, "s1", "runs", "*",
                                             "config.yaml"))[0]) as f:
                config = f.read()
            self.assertIn(os.path.join(self.out, "step1", "m0", "runs"), config)
        # No step 1 and no oracle in the new OUT; the earlier one is as it was.
        self.assertFalse(os.path.exists(os.path.join(out, "step1")))
        self.assertFalse(os.path.exists(os.path.join(out, "oracle")))
        self.assertEqual(
            sorted(glob.glob(os.path.join(self.out, "step1", "**"), recursive=True)), before)
        self.assertRegex(r.stdout, r"\| ILPO, the paper's step 2 \|[^\n]*\| 1 \|")

    def test_bad_input_is_refused(self):
        r = run([sys.executable, os.path.join(SCRIPTS, "coinrun_original_oracle.py"),
                 self.tmp.name + "/none"])
        self.assertEqual(r.returncode, 2, r.stdout)
        self.assertIn("no step1/ below it", r.stdout)
        r = self.oracle("--max-steps", "0")
        self.assertEqual(r.returncode, 2, r.stdout)
        self.assertIn("--max-steps 0: expected a step count >= 1", r.stdout)
        # A binary that fails: said in one line, and no oracle file is left behind.
        fresh = os.path.join(self.tmp.name, "fresh")
        shutil.copytree(os.path.join(self.out, "step1"), os.path.join(fresh, "step1"))
        r = run([sys.executable, os.path.join(SCRIPTS, "coinrun_original_oracle.py"), fresh,
                 "--ilpo", "/bin/false"])
        self.assertEqual(r.returncode, 2, r.stdout)
        self.assertEqual(len(r.stdout.strip().splitlines()), 1, r.stdout)
        self.assertIn("failed (exit 1)", r.stdout)
        self.assertEqual(glob.glob(os.path.join(fresh, "oracle", "*", "*")), [])


if __name__ == "__main__":
    unittest.main()

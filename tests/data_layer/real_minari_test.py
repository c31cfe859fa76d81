"""Both ways with Farama's Minari itself: datasets `ilpo collect` writes load in Minari's own
MinariDataset, and a dataset Minari's own DataCollector writes trains with `ilpo run`.

Usage: real_minari_test.py ILPO_BINARY CARTPOLE_CONFIG
Needs a Python that can import minari and gymnasium (with h5py, numpy and Pillow, which Minari
imports): either installed, or sources named by ILPO_MINARI_REF, a ':'-separated list of folders
put first on sys.path (e.g. a checkout of Minari's and Gymnasium's sources, with whatever
package metadata they need beside them). Without it the test exits 77, which CTest reports as
skipped (SKIP_RETURN_CODE), never as passed.
"""
import os
import subprocess
import sys
import tempfile

SKIP = 77

for folder in reversed([p for p in os.environ.get("ILPO_MINARI_REF", "").split(":") if p]):
    sys.path.insert(0, folder)
try:
    import numpy as np
    import gymnasium as gym
    import minari
    from minari.dataset.minari_dataset import MinariDataset
except Exception as e:  # ImportError, or a package whose metadata is missing
    print("SKIPPED: Minari is not importable (%s: %s); set ILPO_MINARI_REF to the folder(s) "
          "holding Minari's and Gymnasium's sources to run this test" % (type(e).__name__, e))
    sys.exit(SKIP)


def fail(message):
    print("FAILED: " + message)
    sys.exit(1)


def run(args):
    r = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        fail("%s exited %d:\n%s" % (" ".join(args), r.returncode, r.stdout))
    return r.stdout


def load_with_minari(path, obs_shape, obs_dtype, actions):
    ds = MinariDataset(os.path.join(path, "data"))
    space = ds.observation_space
    if not isinstance(space, gym.spaces.Box) or space.shape != obs_shape or space.dtype != obs_dtype:
        fail("%s: observation space %s, expected Box %s %s" % (path, space, obs_shape, obs_dtype))
    if ds.action_space != gym.spaces.Discrete(actions):
        fail("%s: action space %s, expected Discrete(%d)" % (path, ds.action_space, actions))
    minari.dataset.minari_dataset.parse_dataset_id(ds.spec.dataset_id)
    steps = 0
    for ep in ds.iterate_episodes():
        if ep.observations.shape != (len(ep.actions) + 1,) + obs_shape:
            fail("%s: episode %d observations %s" % (path, ep.id, ep.observations.shape))
        if not all(space.contains(o) for o in ep.observations[:: max(1, len(ep.actions) // 5)]):
            fail("%s: episode %d has observations outside the space" % (path, ep.id))
        if not all(ds.action_space.contains(int(a)) for a in ep.actions):
            fail("%s: episode %d has actions outside the space" % (path, ep.id))
        steps += len(ep.actions)
    if steps != ds.total_steps:
        fail("%s: iterated %d steps, total_steps %d" % (path, steps, ds.total_steps))
    meta = ds.storage.metadata
    score = minari.get_normalized_score(ds, np.array([meta["ref_min_score"], meta["ref_max_score"]]))
    if not np.allclose(score, [0.0, 1.0]):
        fail("%s: get_normalized_score gives %s" % (path, score))
    print("%s: %s, %d episodes, %d steps, %s %s" % (
        os.path.basename(path), ds.spec.dataset_id, ds.total_episodes, steps, space, ds.action_space))
    return ds


def main(ilpo, config):
    tmp = tempfile.mkdtemp(prefix="ilpo-real-minari-")
    # ilpo -> Minari.
    cartpole = os.path.join(tmp, "cartpole")
    run([ilpo, "collect", "--env", "CartPole-v1", "--steps", "600", "--clean-episodes", "3",
         "--random-episodes", "3", "--env-param", "max_episode_steps=200", "--out", cartpole])
    ds = load_with_minari(cartpole, (4,), np.float32, 2)
    env = ds.recover_environment()
    if env.spec.id != "CartPole-v1" or env.spec.max_episode_steps != 200 or \
            type(env.unwrapped).__name__ != "CartPoleEnv" or \
            not type(env.unwrapped).__module__.startswith("gymnasium.envs.classic_control"):
        fail("recover_environment() gave %s (%s)" % (env, env.spec))
    obs, _ = env.reset(seed=0)
    print("recover_environment(): %s, time limit %d, reset obs %s" % (
        env, env.spec.max_episode_steps, np.round(obs, 4)))

    coinrun = os.path.join(tmp, "coinrun")
    run([ilpo, "collect", "--env", "CoinRun", "--expert", "planner", "--env-param", "resolution=64",
         "--steps", "300", "--clean-episodes", "2", "--random-episodes", "2", "--out", coinrun])
    load_with_minari(coinrun, (64, 64, 3), np.uint8, 7)

    # Minari -> ilpo: Minari's DataCollector around Gymnasium's own CartPole-v1.
    minari_dir = os.path.join(tmp, "from-minari")
    os.environ["MINARI_DATASETS_PATH"] = os.path.join(tmp, "minari-home")
    collector = minari.DataCollector(gym.make("CartPole-v1"))
    collector.reset(seed=0)
    for _ in range(400):
        _, _, terminated, truncated, _ = collector.step(collector.action_space.sample())
        if terminated or truncated:
            collector.reset()
    made = collector.create_dataset("ilpo-test/cartpole-random-v0", algorithm_name="random",
                                    author="ilpo tests", code_permalink="https://example.org",
                                    author_email="none@example.org", description="test")
    os.rename(str(made.storage.data_path).rstrip("/")[: -len("/data")], minari_dir)
    out = os.path.join(tmp, "run")
    run([ilpo, "run", config, "--set", "demos.path=" + minari_dir, "--set", "ilpo.epochs=1",
         "--set", "schedule.interactions=0", "--set", "schedule.eval_episodes=1", "--out", out])
    if not os.path.exists(os.path.join(out, "curves.csv")):
        fail("ilpo run on Minari's dataset wrote no curves.csv")
    print("ilpo run on Minari's own CartPole-v1 dataset: %s/curves.csv written" % out)
    subprocess.run(["rm", "-rf", tmp])
    print("OK")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])

// `ilpo sweep --slurm` against a real single-node Slurm (scripts/slurm_local.sh), when Slurm is
// installed and we are root: the merged curves of a sweep run as a job array equal those of the
// same sweep run locally with --jobs 2; a task cancelled midway and re-submitted loses nothing
// and duplicates nothing.
#include <unistd.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <regex>
#include <thread>

#include "experiments/cli_support.h"
#include "experiments/sweep_support.h"
#include "test_environment.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

bool slurm_installed() {
  return ::geteuid() == 0 &&
         run_shell("command -v sbatch && command -v slurmctld && command -v munged").status == 0;
}

/// A private cluster for this test process: own directory and ports, stopped at scope exit.
struct LocalSlurm {
  std::string dir, env;
  bool up = false;
  LocalSlurm() {
    dir = "/tmp/ilpo-slurm-test-" + std::to_string(::getpid());
    const std::string port = std::to_string(17000 + 2 * (::getpid() % 400));
    env = "ILPO_SLURM_DIR=" + dir + " ILPO_SLURM_PORT=" + port + " SLURM_CONF=" + dir +
          "/slurm.conf ";
    const auto r =
        run_shell(env + std::string(ILPO_TEST_DATA_DIR) + "/../../scripts/slurm_local.sh start");
    INFO(r.output);
    up = r.status == 0;
  }
  ~LocalSlurm() {
    run_shell(env + std::string(ILPO_TEST_DATA_DIR) + "/../../scripts/slurm_local.sh stop");
  }
  CommandResult ilpo(const std::string& args) const { return run_ilpo_with_env(env, args); }
  static CommandResult run_ilpo_with_env(const std::string& env, const std::string& args) {
    return run_shell(env + std::string(ILPO_BINARY) + " " + args);
  }
  /// Waits until none of `jobs` (comma-separated ids) is queued or running.
  bool wait_for(const std::string& jobs, int seconds) const {
    const auto deadline = Clock::now() + std::chrono::seconds(seconds);
    while (Clock::now() < deadline) {
      const auto q = run_shell(env + "squeue -h -j " + jobs);
      if (q.status == 0 && q.output.find_first_not_of(" \n") == std::string::npos) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    return false;
  }
};

/// "submitted preparation job P and array job A" -> {P, A}.
std::pair<std::string, std::string> submitted_jobs(const std::string& output) {
  std::smatch m;
  const std::regex pattern("submitted preparation job ([0-9]+) and array job ([0-9]+)");
  if (!std::regex_search(output, m, pattern)) return {"", ""};
  return {m[1], m[2]};
}

std::string sweep_yaml() {
  // Four runs of a few seconds each, no training: the point is the plumbing.
  return "name: slurm_tiny\n"
         "env: {name: CartPole-v1}\n"
         "schedule: {interactions: 200, eval_every: 50, eval_episodes: 3}\n"
         "sweep:\n"
         "  seeds: 2\n"
         "  grid:\n"
         "    method: [random, expert]\n";
}

}  // namespace

TEST_CASE("a sweep run as a Slurm job array merges to the same curves as a local one",
          "[slurm_cluster]") {
  if (!slurm_installed())
    ILPO_SKIP("needs root and Slurm (slurm-wlm, munge; scripts/setup.sh installs them)");
  TempDir dir("slurm");
  write_text(dir.path / "s.yaml", sweep_yaml());
  const std::string config = (dir.path / "s.yaml").string();
  const auto local = run_ilpo("sweep " + config + " --jobs 2 --out " + dir.str() + "/local");
  INFO(local.output);
  REQUIRE(local.status == 0);
  const auto expected = csv_without_wall_seconds(dir.path / "local" / "curves.csv");
  REQUIRE(expected.size() == 1 + 4 * 5);

  LocalSlurm slurm;
  REQUIRE(slurm.up);

  // The whole sweep as an array.
  const std::string out = dir.str() + "/cluster";
  const auto submitted = slurm.ilpo("sweep " + config + " --slurm --out " + out);
  INFO(submitted.output);
  REQUIRE(submitted.status == 0);
  const auto [prepare, array] = submitted_jobs(submitted.output);
  REQUIRE_FALSE(array.empty());
  REQUIRE(slurm.wait_for(prepare + "," + array, 240));
  CHECK(csv_without_wall_seconds(fs::path(out) / "curves.csv") == expected);
  CHECK_THAT(slurm.ilpo("sweep status " + out).output, Catch::Contains("4 finished"));
  // Re-submitting a finished sweep submits nothing.
  CHECK_THAT(slurm.ilpo("sweep " + config + " --slurm --out " + out).output,
             Catch::Contains("nothing to submit"));

  // One task cancelled midway: the re-submission runs exactly what is missing.
  const std::string out2 = dir.str() + "/cancelled";
  // ILPO runs of several seconds (tiny step 1, 2000 step-2 updates), sharing one dataset that
  // the preparation job generates.
  write_text(dir.path / "slow.yaml",
             "name: slurm_slow\n"
             "method: ilpo\n"
             "env: {name: CartPole-v1}\n"
             "demos: {generate: {steps: 2000}, cache_dir: " +
                 dir.str() +
                 "/demos}\n"
                 "ilpo: {epochs: 1}\n"
                 "schedule: {interactions: 2000, eval_every: 500, eval_episodes: 3}\n"
                 "sweep: {seeds: 4}\n");
  const std::string slow = (dir.path / "slow.yaml").string();
  const auto local_slow = run_ilpo("sweep " + slow + " --jobs 2 --out " + dir.str() + "/local2");
  REQUIRE(local_slow.status == 0);
  const auto expected_slow = csv_without_wall_seconds(dir.path / "local2" / "curves.csv");
  const auto first = slurm.ilpo("sweep " + slow + " --slurm --max-parallel 1 --out " + out2);
  INFO(first.output);
  const auto [prepare2, array2] = submitted_jobs(first.output);
  REQUIRE_FALSE(array2.empty());
  // Cancel task 1 once it runs (or is about to): with --max-parallel 1 the others wait.
  const auto deadline = Clock::now() + std::chrono::seconds(120);
  bool cancelled = false;
  while (Clock::now() < deadline && !cancelled) {
    const auto state = run_shell(slurm.env + "squeue -h -o %T -j " + array2 + "_1");
    if (state.output.find("RUNNING") != std::string::npos) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // midway through the run
      cancelled = run_shell(slurm.env + "scancel " + array2 + "_1").status == 0;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  REQUIRE(cancelled);
  REQUIRE(slurm.wait_for(prepare2 + "," + array2, 240));
  const auto status = slurm.ilpo("sweep status " + out2);
  INFO(status.output);
  CHECK_THAT(status.output, Catch::Contains("3 finished"));
  const auto again = slurm.ilpo("sweep " + slow + " --slurm --out " + out2);
  INFO(again.output);
  CHECK_THAT(again.output, Catch::Contains("--array=1 "));
  const auto [prepare3, array3] = submitted_jobs(again.output);
  REQUIRE_FALSE(array3.empty());
  REQUIRE(slurm.wait_for(prepare3 + "," + array3, 240));
  CHECK(csv_without_wall_seconds(fs::path(out2) / "curves.csv") == expected_slow);
}

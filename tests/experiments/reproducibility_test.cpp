// Same config and seeds on the CPU give the same learning curves: twice in a row, and whether a
// sweep runs them one at a time or two at a time (wall_seconds aside), for ILPO, BC and BCO.
#include <catch2/catch.hpp>

#include "experiments/cli_support.h"
#include "experiments/sweep_support.h"

namespace {

/// Short but real training runs of the three learning methods, sharing one small dataset.
std::string learning_sweep_yaml(const std::string& demos_dir) {
  return "name: repro\n"
         "env: {name: CartPole-v1}\n"
         "demos: {generate: {steps: 1500}, cache_dir: " +
         demos_dir +
         "}\n"
         "ilpo: {epochs: 1}\n"
         "bc: {epochs: 1}\n"
         "bco: {pre_interactions: 20, steps_per_iteration: 20, inverse_updates: 20, "
         "policy_updates: 20}\n"
         "schedule: {interactions: 60, eval_every: 20, eval_episodes: 2}\n"
         "sweep:\n"
         "  seeds: 2\n"
         "  grid:\n"
         "    method: [ilpo, bc, bco]\n";
}

}  // namespace

TEST_CASE("ILPO, BC and BCO curves are identical across repeats and --jobs 1 vs 2",
          "[sweep][reproducibility]") {
  TempDir dir("repro");
  write_text(dir.path / "s.yaml", learning_sweep_yaml(dir.str() + "/demos"));
  const std::string config = (dir.path / "s.yaml").string();
  const auto one = run_ilpo("sweep " + config + " --jobs 1 --out " + dir.str() + "/a");
  INFO(one.output);
  REQUIRE(one.status == 0);
  const auto two = run_ilpo("sweep " + config + " --jobs 2 --out " + dir.str() + "/b");
  INFO(two.output);
  REQUIRE(two.status == 0);
  const auto a = csv_without_wall_seconds(dir.path / "a" / "curves.csv");
  REQUIRE(a.size() == 1 + 6 * 4);  // 3 methods x 2 seeds x evaluations at 0, 20, 40, 60
  CHECK(a == csv_without_wall_seconds(dir.path / "b" / "curves.csv"));

  // A single run repeated into a fresh directory: the same bytes, metric columns included.
  const std::string run_config = dir.str() + "/a/runs/CartPole-v1__bco__s1/sweep_config.yaml";
  const auto again = run_ilpo("run " + run_config + " --out " + dir.str() + "/c");
  INFO(again.output);
  REQUIRE(again.status == 0);
  CHECK(csv_without_wall_seconds(dir.path / "a" / "runs" / "CartPole-v1__bco__s1" / "curves.csv") ==
        csv_without_wall_seconds(dir.path / "c" / "curves.csv"));
}

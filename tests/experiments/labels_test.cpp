// `ilpo labels`: step 2's latent label for every action at the states of a walk, from a real
// CartPole-v1 run's step-1 checkpoint; bad input exits 2.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include <catch2/catch.hpp>

#include "cli_support.h"

namespace {

// The numbers printed after a line's first ':'.
std::vector<double> numbers_after_colon(const std::string& line) {
  std::stringstream values(line.substr(line.find(':') + 1));
  std::vector<double> numbers;
  for (double v; values >> v;) numbers.push_back(v);
  return numbers;
}

}  // namespace

TEST_CASE("ilpo labels labels each action's outcome along a walk", "[cli][labels]") {
  TempDir dir("labels");
  const std::string out = dir.str() + "/run";
  const CommandResult trained = run_ilpo(
      "run --set seeds=1 --set ilpo.epochs=1 --set demos.generate.steps=2000 "
      "--set demos.cache_dir=" +
      dir.str() + "/demos --set schedule.interactions=2 --set schedule.eval_every=2 " +
      "--set schedule.eval_episodes=1 --out " + out);
  INFO(trained.output);
  REQUIRE(trained.status == 0);

  const CommandResult r =
      run_ilpo("labels " + out + "/seed_0 --env CartPole-v1 --walk 0,1,1 --seed 3");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const auto states = lines_starting_with(r.output, "step ");
  REQUIRE(states.size() == 4);  // the reset state and the three the walk reaches
  for (const std::string& line : states) {
    CHECK_THAT(line, Catch::Contains("pi(z|s):") && Catch::Contains(" a0->z") &&
                         Catch::Contains(" a1->z"));
    CHECK_THAT(line, !Catch::Contains(" a2->z"));  // CartPole has two actions
    // The seed directory holds step 2's checkpoint too: its remap's action for each latent.
    CHECK_THAT(line, Catch::Contains("| remap: z0->a") && Catch::Contains(" z1->a"));
  }
  // Given the step-1 file alone there is no remap to show.
  const CommandResult step1_only =
      run_ilpo("labels " + out + "/seed_0/ilpo_step1.pt --env CartPole-v1");
  REQUIRE(step1_only.status == 0);
  CHECK_THAT(step1_only.output, !Catch::Contains("remap:"));
  CHECK_THAT(r.output, Catch::Contains("state distance"));  // auto, for vectors

  // --distances: each outcome's distance to every latent, whose smallest is the printed label.
  const CommandResult d =
      run_ilpo("labels " + out + "/seed_0 --env CartPole-v1 --walk 1 --distances");
  INFO(d.output);
  REQUIRE(d.status == 0);
  const auto labelled = lines_starting_with(d.output, "step ");
  const auto rows = lines_starting_with(d.output, "    a");
  REQUIRE(labelled.size() == 2);
  REQUIRE(rows.size() == 4);  // 2 states x 2 actions
  for (size_t i = 0; i < rows.size(); ++i) {
    const std::vector<double> distances = numbers_after_colon(rows[i]);
    REQUIRE(distances.size() == 2);  // |Z| = CartPole's 2 actions
    const size_t closest = distances[0] <= distances[1] ? 0 : 1;
    const std::string label = "a" + std::to_string(i % 2) + "->z" + std::to_string(closest);
    CHECK_THAT(labelled[i / 2], Catch::Contains(label));
  }

  // --remap-table: π_ξ(a | z, s) in full, one distribution per latent whose likeliest action is
  // the one the summary line names, and the scores the greedy action is the argmax of.
  const CommandResult t =
      run_ilpo("labels " + out + "/seed_0 --env CartPole-v1 --remap-table --seed 3");
  INFO(t.output);
  REQUIRE(t.status == 0);
  const auto summary = lines_starting_with(t.output, "step ");
  const auto table = lines_starting_with(t.output, "    remap z");
  REQUIRE(summary.size() == 1);
  REQUIRE(table.size() == 2);  // |Z| = 2
  for (size_t z = 0; z < table.size(); ++z) {
    const std::vector<double> p = numbers_after_colon(table[z]);
    REQUIRE(p.size() == 2);
    CHECK(p[0] + p[1] == Approx(1.0).margin(0.011));  // printed to two decimals
    const std::string likeliest = p[0] >= p[1] ? "0" : "1";
    if (std::abs(p[0] - p[1]) > 0.011)
      CHECK_THAT(summary[0], Catch::Contains(" z" + std::to_string(z) + "->a" + likeliest));
  }
  const auto scores = lines_starting_with(t.output, "    greedy scores (argmax_latent):");
  REQUIRE(scores.size() == 1);
  CHECK(lines_starting_with(r.output, "    remap z").empty());  // only when asked
  const CommandResult no_remap =
      run_ilpo("labels " + out + "/seed_0/ilpo_step1.pt --env CartPole-v1 --remap-table");
  CHECK(no_remap.status == 2);
  CHECK_THAT(no_remap.output,
             Catch::Contains("--remap-table: ") && Catch::Contains("ilpo_step2.pt"));

  // --oracle: one episode acted from every action's true outcome; CartPole pays 1 per step, so
  // the return is the episode's length, and the action list has one entry per step.
  int expected_steps = 0;
  for (const std::string rule : {"expected", "likeliest"}) {
    const CommandResult o =
        run_ilpo("labels " + out + "/seed_0/ilpo_step1.pt --env CartPole-v1 --oracle " + rule);
    INFO(o.output);
    REQUIRE(o.status == 0);
    const auto result = lines_starting_with(o.output, "oracle (" + rule + "): return ");
    REQUIRE(result.size() == 1);
    std::stringstream in(result[0].substr(result[0].find("return ") + 7));
    double total = 0;
    int steps = 0;
    std::string after;
    in >> total >> after >> steps;
    CHECK(steps >= 1);
    CHECK(total == steps);
    if (rule == "expected") expected_steps = steps;
    const auto actions = lines_starting_with(o.output, "actions: ");
    REQUIRE(actions.size() == 1);
    CHECK(std::count(actions[0].begin(), actions[0].end(), ',') == steps - 1);
  }
  // --max-steps stops the oracle's episode there (the same episode: the oracle is
  // deterministic), and is refused without --oracle.
  REQUIRE(expected_steps > 3);
  const CommandResult capped =
      run_ilpo("labels " + out + "/seed_0 --env CartPole-v1 --oracle expected --max-steps 3");
  INFO(capped.output);
  CHECK(capped.status == 0);
  CHECK_THAT(capped.output, Catch::Contains("oracle (expected): return 3 after 3 steps (stopped "
                                            "at --max-steps)"));
  const CommandResult cap_alone =
      run_ilpo("labels " + out + "/seed_0 --env CartPole-v1 --max-steps 3");
  CHECK(cap_alone.status == 2);
  CHECK_THAT(cap_alone.output, Catch::Contains("--max-steps caps the --oracle's episode"));
  const CommandResult oracle_walk =
      run_ilpo("labels " + out + "/seed_0 --env CartPole-v1 --oracle expected --walk 1");
  CHECK(oracle_walk.status == 2);
  CHECK_THAT(oracle_walk.output, Catch::Contains("drop --walk"));

  // Bad input: one line naming what was wrong, exit 2.
  const CommandResult bad_action =
      run_ilpo("labels " + out + "/seed_0 --env CartPole-v1 --walk 0,2");
  CHECK(bad_action.status == 2);
  CHECK_THAT(bad_action.output, Catch::Contains("--walk: '2' is not an action index in 0..1"));
  const CommandResult other_env = run_ilpo("labels " + out + "/seed_0 --env Acrobot-v1");
  CHECK(other_env.status == 2);
  CHECK_THAT(other_env.output, Catch::Contains("another shape"));
  const CommandResult missing = run_ilpo("labels " + dir.str() + "/nothing --env CartPole-v1");
  CHECK(missing.status == 2);
}

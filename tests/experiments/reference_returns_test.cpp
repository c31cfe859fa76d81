// The random and expert reference returns, computed once per process for every run of a sweep
// that shares their env and evaluation protocol.
#include <cmath>

#include <catch2/catch.hpp>

#include "experiments/config/config_tree.h"
#include "experiments/config/experiment_config.h"
#include "experiments/runner/reference_returns.h"

namespace {

/// CartPole-v1 capped at 60 steps, then each --set override.
ilpo::config::ExperimentConfig cartpole(std::initializer_list<const char*> overrides = {}) {
  ilpo::config::ConfigTree tree = ilpo::config::ConfigTree::load_string(
      "env: {name: CartPole-v1, params: {max_episode_steps: 60}}\nmethod: random\n",
      "reference.yaml");
  for (const char* o : overrides) tree.apply_override(o);
  return ilpo::config::to_experiment_config(tree, "reference");
}

}  // namespace

TEST_CASE("reference returns are evaluated once per env and protocol", "[run][memo]") {
  using ilpo::runner::expert_reference_return;
  using ilpo::runner::random_reference_return;
  using ilpo::runner::reference_evaluations_run;
  const auto greedy = cartpole();
  const int before = reference_evaluations_run();
  const double random = random_reference_return(greedy);
  CHECK(reference_evaluations_run() == before + 1);
  CHECK(random_reference_return(greedy) == random);  // remembered: no second evaluation
  CHECK(reference_evaluations_run() == before + 1);
  // Random actions in CartPole last about 20 steps: well under the 60-step cap.
  CHECK(random > 5.0);
  CHECK(random < 60.0);

  const std::optional<double> expert = expert_reference_return(greedy);
  REQUIRE(expert.has_value());
  CHECK(*expert == Approx(60.0));  // the scripted expert balances to the cap
  CHECK(reference_evaluations_run() == before + 2);
  CHECK(*expert_reference_return(greedy) == *expert);
  CHECK(reference_evaluations_run() == before + 2);

  // Another protocol or another env is another value, evaluated afresh.
  const auto capped = cartpole({"schedule.eval_max_steps=10"});
  CHECK(random_reference_return(capped) <= 10.0);
  CHECK(*expert_reference_return(capped) == Approx(10.0));
  CHECK(reference_evaluations_run() == before + 4);
  const auto longer = cartpole({"env.params.max_episode_steps=80"});
  CHECK(*expert_reference_return(longer) == Approx(80.0));
  CHECK(reference_evaluations_run() == before + 5);

  // An expert the env does not have: nothing, and nothing evaluated.
  const auto unknown = cartpole({"demos.generate.expert=planner"});
  CHECK_FALSE(expert_reference_return(unknown).has_value());
  CHECK(reference_evaluations_run() == before + 5);
}

// The CoinRun planning expert: solves fixed levels, replans off its plan, and shows that
// generated levels are solvable.
#include <catch2/catch.hpp>

#include <map>

#include "base/input_error.h"
#include "envs/coinrun/coinrun_env.h"
#include "envs/experts/coinrun_planner.h"
#include "envs/experts/expert.h"
#include "envs/random.h"
#include "envs/registry.h"

using namespace ilpo::envs;
using coinrun::CoinRunEnv;
using coinrun::DistributionMode;

namespace {

struct Score {
  int solved = 0;
  int episodes = 0;
};

/// Plays levels first..first+count-1 with the registered planner, `noise` random actions.
Score play(const std::string& mode, uint32_t first, int count, double noise = 0.0) {
  auto env_ptr = make_env("CoinRun", {{"distribution_mode", mode}, {"resolution", "64"}});
  auto& env = dynamic_cast<CoinRunEnv&>(*env_ptr);
  auto planner = make_expert("planner", env.spec());
  Rng rng(3);
  Score score;
  for (uint32_t level = first; level < first + static_cast<uint32_t>(count); ++level) {
    Observation obs;
    env.reset_to_level(level, obs);
    planner->begin_episode();
    StepResult r;
    do {
      int action = planner->act(env, obs);
      if (noise > 0 && rng.bernoulli(noise)) action = rng.uniform_int(env.spec().num_actions);
      env.step(action, r);
      std::swap(obs, r.observation);
    } while (!r.terminated && !r.truncated);
    score.solved += r.reward > 0 ? 1 : 0;
    ++score.episodes;
  }
  return score;
}

/// Levels whose start the search cannot connect to the coin within the time limit.
std::vector<uint32_t> unsolvable(DistributionMode mode, uint32_t first, int count) {
  CoinRunPlannerOptions options;
  options.max_expansions = 100000;
  std::vector<uint32_t> failed;
  for (uint32_t seed = first; seed < first + static_cast<uint32_t>(count); ++seed) {
    const coinrun::Level level = coinrun::generate_level(seed, mode);
    const CoinRunPlan plan =
        CoinRunPlanner::search(level, coinrun::initial_state(level), 1000, options);
    if (!plan.reaches_coin) failed.push_back(seed);
  }
  return failed;
}

}  // namespace

TEST_CASE("the planner is CoinRun's registered expert", "[envs][coinrun][planner]") {
  auto env = make_env("CoinRun");
  CHECK(expert_names("CoinRun") == std::vector<std::string>{"planner"});
  CHECK(make_expert("planner", env->spec())->name() == "planner");
  auto cartpole = make_env("CartPole-v1");
  CoinRunPlanner planner;
  CHECK_THROWS_AS(planner.act(*cartpole, cartpole->reset(0)), ilpo::InputError);
}

TEST_CASE("the planner solves a fixed set of easy and hard levels", "[envs][coinrun][planner]") {
  const std::string mode = GENERATE(as<std::string>{}, "easy", "hard");
  const Score s = play(mode, 0, 100);
  WARN("planner, " << mode << ": solved " << s.solved << " of " << s.episodes << " levels");
  CHECK(s.solved >= (mode == "easy" ? 98 : 95));
}

TEST_CASE("the planner recovers from actions it did not choose", "[envs][coinrun][planner]") {
  auto env_ptr =
      make_env("CoinRun", {{"resolution", "64"}, {"start_level", "12"}, {"num_levels", "1"}});
  auto& env = dynamic_cast<CoinRunEnv&>(*env_ptr);
  CoinRunPlanner planner;
  Observation obs = env.reset(0);
  planner.begin_episode();
  StepResult r;
  for (int t = 0; t < 6; ++t) {  // a few steps left, against the plan
    planner.act(env, obs);
    env.step(0, r);
    obs = r.observation;
  }
  const int64_t searches = planner.searches();
  do {
    env.step(planner.act(env, obs), r);
    obs = r.observation;
  } while (!r.terminated && !r.truncated);
  CHECK(searches >= 2);
  CHECK(r.reward == 10.0);
  // With procgen's 15 actions too.
  auto wide = make_env("CoinRun", {{"action_set", "procgen"}, {"resolution", "64"}});
  obs = wide->reset(4);
  planner.begin_episode();
  do {
    wide->step(planner.act(*wide, obs), r);
    obs = r.observation;
  } while (!r.terminated && !r.truncated);
  CHECK(r.reward == 10.0);
}

TEST_CASE("generated levels are solvable (3000 per mode)", "[envs][coinrun][planner]") {
  for (const auto mode : {DistributionMode::Easy, DistributionMode::Hard}) {
    const std::vector<uint32_t> failed = unsolvable(mode, 1000, 3000);
    INFO("unsolved seeds: " << Catch::Detail::stringify(failed));
    CHECK(failed.empty());
  }
}

TEST_CASE("generated levels are solvable (30000 per mode)", "[envs][coinrun][planner][.slow]") {
  for (const auto mode : {DistributionMode::Easy, DistributionMode::Hard}) {
    const std::vector<uint32_t> failed = unsolvable(mode, 100000, 30000);
    INFO("unsolved seeds: " << Catch::Detail::stringify(failed));
    CHECK(failed.empty());
  }
}

namespace {

/// Under coinrun2018 rules: the planner's episodes on levels first..first+count-1 (the coin's
/// reward comes a step before the end, so returns are summed), by difficulty.
std::map<int, Score> play_2018(uint32_t first, int count, bool high, double noise = 0.0) {
  auto env_ptr = make_env("CoinRun", {{"rules", "coinrun2018"},
                                      {"resolution", "64"},
                                      {"action_set", "original"},
                                      {"high_difficulty", high ? "true" : "false"}});
  auto& env = dynamic_cast<CoinRunEnv&>(*env_ptr);
  auto planner = make_expert("planner", env.spec());
  Rng rng(5);
  std::map<int, Score> scores;
  for (uint32_t level = first; level < first + static_cast<uint32_t>(count); ++level) {
    Observation obs;
    env.reset_to_level(level, obs);
    planner->begin_episode();
    StepResult r;
    double total = 0;
    do {
      int action = planner->act(env, obs);
      if (noise > 0 && rng.bernoulli(noise)) action = rng.uniform_int(env.spec().num_actions);
      env.step(action, r);
      total += r.reward;
      std::swap(obs, r.observation);
    } while (!r.terminated && !r.truncated);
    Score& s = scores[env.level().difficulty];
    s.solved += total > 0 ? 1 : 0;
    ++s.episodes;
  }
  return scores;
}

}  // namespace

TEST_CASE("the planner solves coinrun2018 levels", "[envs][coinrun][planner][coinrun2018]") {
  // `ilpo envs describe-level --env-param rules=coinrun2018 --count 5000 --plan` measured every
  // one of levels 0-4999 solved (docs/coinrun_log.md); here 300 of them and 100 at difficulty 3.
  for (const auto& [difficulty, s] : play_2018(0, 300, false)) {
    INFO("difficulty " << difficulty);
    CHECK(s.solved == s.episodes);
  }
  const Score high = play_2018(0, 100, true).at(3);
  CHECK(high.solved == high.episodes);
  // The configs' easy and hard levels (configs/paper/coinrun_original_cpu.yaml).
  CHECK(play_2018(2, 1, false).at(1).solved == 1);
  CHECK(play_2018(2973, 1, false).at(3).solved == 1);
  // With a quarter of the actions random, as for demonstrations, it still reaches most coins.
  int solved = 0, episodes = 0;
  for (const auto& [difficulty, s] : play_2018(0, 90, false, 0.25))
    solved += s.solved, episodes += s.episodes;
  WARN("coinrun2018 planner with 25% random actions: " << solved << " of " << episodes);
  CHECK(solved >= episodes * 2 / 3);
}

// The CoinRun environment: registration and parameters, level selection, image observations,
// snapshots and the time limit.
#include <catch2/catch.hpp>

#include <set>

#include "envs/coinrun/coinrun_env.h"
#include "envs/registry.h"

using namespace ilpo::envs;
using coinrun::CoinRunEnv;

namespace {
const CoinRunEnv& as_coinrun(const Env& env) {
  return dynamic_cast<const CoinRunEnv&>(env);
}
}  // namespace

TEST_CASE("CoinRun registers its parameters", "[envs][coinrun][registry]") {
  auto env = make_env("CoinRun");
  CHECK(env->spec().observation_space.dtype == ObsDtype::UInt8);
  CHECK(env->spec().observation_space.shape == std::vector<int64_t>{128, 128, 3});
  CHECK(env->spec().num_actions == 7);
  CHECK(env->spec().max_episode_steps == 1000);
  CHECK(as_coinrun(*env).options().paint_velocity);
  CHECK(as_coinrun(*env).options().mode == coinrun::DistributionMode::Easy);

  auto small = make_env("CoinRun", {{"resolution", "64"},
                                    {"distribution_mode", "hard"},
                                    {"action_set", "procgen"},
                                    {"paint_velocity", "false"}});
  CHECK(small->spec().observation_space.shape == std::vector<int64_t>{64, 64, 3});
  CHECK(small->spec().num_actions == 15);
  CHECK(as_coinrun(*small).options().mode == coinrun::DistributionMode::Hard);
  CHECK(!as_coinrun(*small).options().paint_velocity);

  CHECK_THROWS_WITH(make_env("CoinRun", {{"resolution", "96"}}), Catch::Contains("64 or 128"));
  CHECK_THROWS_WITH(make_env("CoinRun", {{"distribution_mode", "memory"}}),
                    Catch::Contains("hard"));
  CHECK_THROWS_WITH(make_env("CoinRun", {{"levels", "3"}}), Catch::Contains("num_levels"));
  CHECK(make_env("CoinRun", {{"max_episode_steps", "50"}})->spec().max_episode_steps == 50);
}

TEST_CASE("start_level and num_levels select the set of levels", "[envs][coinrun]") {
  auto one = make_env("CoinRun", {{"start_level", "42"}, {"num_levels", "1"}});
  auto three = make_env("CoinRun", {{"start_level", "7"}, {"num_levels", "3"}});
  auto any = make_env("CoinRun");
  std::set<uint32_t> seen_one, seen_three, seen_any;
  for (uint64_t seed = 0; seed < 60; ++seed) {
    one->reset(seed);
    three->reset(seed);
    any->reset(seed);
    seen_one.insert(as_coinrun(*one).level().seed);
    seen_three.insert(as_coinrun(*three).level().seed);
    seen_any.insert(as_coinrun(*any).level().seed);
  }
  CHECK(seen_one == std::set<uint32_t>{42});
  CHECK(seen_three == std::set<uint32_t>{7, 8, 9});
  CHECK(seen_any.size() == 60);
}

TEST_CASE("actions map to procgen's moves", "[envs][coinrun]") {
  auto paper = make_env("CoinRun");
  auto procgen = make_env("CoinRun", {{"action_set", "procgen"}});
  const auto& p = as_coinrun(*paper);
  const auto& q = as_coinrun(*procgen);
  // left, right, jump, down, jump-left, jump-right, no-op
  CHECK(p.move_for_action(0) == coinrun::move::kLeft);
  CHECK(p.move_for_action(1) == coinrun::move::kRight);
  CHECK(p.move_for_action(2) == coinrun::move::kJump);
  CHECK(p.move_for_action(3) == coinrun::move::kDown);
  CHECK(p.move_for_action(4) == coinrun::move::kJumpLeft);
  CHECK(p.move_for_action(5) == coinrun::move::kJumpRight);
  CHECK(p.move_for_action(6) == coinrun::move::kNone);
  for (int a = 0; a < 7; ++a) CHECK(p.action_for_move(p.move_for_action(a)) == a);
  for (int a = 0; a < 9; ++a) CHECK(q.move_for_action(a) == a);
  for (int a = 9; a < 15; ++a) CHECK(q.move_for_action(a) == coinrun::move::kNone);
}

TEST_CASE("snapshots and state vectors restore the episode exactly", "[envs][coinrun]") {
  auto env_ptr = make_env("CoinRun", {{"resolution", "64"}, {"distribution_mode", "hard"}});
  auto& env = dynamic_cast<CoinRunEnv&>(*env_ptr);
  env.reset(5);
  StepResult r;
  for (int t = 0; t < 10; ++t) env.step(1, r);
  const CoinRunEnv::Snapshot snap = env.snapshot();
  const std::vector<double> vec = env.state_vector();
  std::vector<StepResult> first;
  for (int t = 0; t < 15 && !r.terminated; ++t) {
    env.step(t % 7, r);
    first.push_back(r);
  }
  env.restore(snap);
  CHECK(env.elapsed_steps() == 10);
  CHECK(env.state() == snap.state);
  for (size_t t = 0; t < first.size(); ++t) {
    env.step(static_cast<int>(t) % 7, r);
    CHECK(r.observation.pixels == first[t].observation.pixels);
    CHECK(r.reward == first[t].reward);
  }
  env.set_state_vector(vec, 10);
  CHECK(env.state() == snap.state);
  CHECK(env.state_vector() == vec);
}

TEST_CASE("an idle agent is truncated at the time limit", "[envs][coinrun]") {
  auto env = make_env("CoinRun", {{"resolution", "64"}, {"start_level", "1"}, {"num_levels", "1"}});
  const Observation obs = env->reset(0);
  CHECK(obs.pixels.size() == 64u * 64u * 3u);
  CHECK(obs.values.empty());
  StepResult r;
  int steps = 0;
  do {
    env->step(6, r);  // no-op
    ++steps;
  } while (!r.terminated && !r.truncated);
  CHECK(steps == 1000);
  CHECK(r.truncated);
  CHECK(!r.terminated);
  CHECK(r.reward == 0.0);
}

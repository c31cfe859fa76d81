// CoinRun speed figures (hidden: run with `test_envs "[.bench]"`; never a timed assertion).
// Steps per second with rendering and random actions at 64 and 128, level resets included;
// and the planner's pace at collecting demonstration episodes with ilpo collect's default noise.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>

#include "envs/coinrun/coinrun_env.h"
#include "envs/experts/coinrun_planner.h"
#include "envs/random.h"
#include "envs/registry.h"

using namespace ilpo::envs;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Random-action steps per second of one env on this thread, rendering every step.
double steps_per_second(const EnvParams& params, double seconds) {
  auto env = make_env("CoinRun", params);
  Rng rng(12345);
  StepResult r;
  env->reset(0, r.observation);
  int64_t steps = 0;
  const auto start = Clock::now();
  while (seconds_since(start) < seconds) {
    for (int k = 0; k < 2048; ++k, ++steps) {
      env->step(rng.uniform_int(env->spec().num_actions), r);
      if (r.terminated || r.truncated) env->reset(std::nullopt, r.observation);
    }
  }
  return static_cast<double>(steps) / seconds_since(start);
}

}  // namespace

TEST_CASE("CoinRun steps per second", "[envs][coinrun][.bench]") {
  for (const char* mode : {"easy", "hard"})
    for (const char* res : {"64", "128"}) {
      const double rate = steps_per_second({{"distribution_mode", mode}, {"resolution", res}}, 2.0);
      std::printf("CoinRun %-4s %3sx%-3s random actions, rendering: %9.0f steps/s\n", mode, res,
                  res, rate);
      CHECK(rate > 0);
    }
}

TEST_CASE("CoinRun planner demonstration pace", "[envs][coinrun][.bench]") {
  for (const char* mode : {"easy", "hard"}) {
    auto env = make_env("CoinRun", {{"distribution_mode", mode}, {"resolution", "64"}});
    CoinRunPlanner planner;
    Rng noise(7);
    int solved = 0, episodes = 0;
    int64_t steps = 0;
    const auto start = Clock::now();
    for (; episodes < 1000; ++episodes) {
      Observation obs = env->reset(static_cast<uint64_t>(episodes));
      planner.begin_episode();
      StepResult r;
      do {
        int action = planner.act(*env, obs);
        if (noise.bernoulli(0.25)) action = noise.uniform_int(env->spec().num_actions);
        env->step(action, r);
        std::swap(obs, r.observation);
        ++steps;
      } while (!r.terminated && !r.truncated);
      solved += r.reward > 0 ? 1 : 0;
    }
    const double elapsed = seconds_since(start);
    std::printf(
        "planner %-4s: 1000 episodes with 25%% random actions in %.1f s (%lld steps, %lld "
        "searches), %d reached the coin\n",
        mode, elapsed, static_cast<long long>(steps), static_cast<long long>(planner.searches()),
        solved);
    CHECK(solved > 0);
  }
}

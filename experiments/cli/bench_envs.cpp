// `ilpo bench envs`: environment steps per second, single env and vectorised.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "envs/random.h"
#include "envs/registry.h"
#include "envs/vector_env.h"
#include "experiments/cli/bench_subcommands.h"

namespace ilpo::cli {

namespace {

using Clock = std::chrono::steady_clock;

/// A fixed table of uniformly random actions, so the figure measures the env, not the RNG.
std::vector<int> random_actions(int num_actions, size_t count) {
  envs::Rng rng(12345);
  std::vector<int> actions(count);
  for (auto& a : actions) a = rng.uniform_int(num_actions);
  return actions;
}

double single_env_rate(const std::string& name, double seconds) {
  auto env = envs::make_env(name);
  const auto actions = random_actions(env->spec().num_actions, 1 << 16);
  envs::StepResult r;
  env->reset(0, r.observation);
  int64_t steps = 0;
  const auto start = Clock::now();
  double elapsed = 0;
  while (elapsed < seconds) {
    for (int k = 0; k < 4096; ++k, ++steps) {
      env->step(actions[steps & 0xFFFF], r);
      if (r.terminated || r.truncated) env->reset(std::nullopt, r.observation);
    }
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  }
  return steps / elapsed;
}

double vector_env_rate(const std::string& name, int num_envs, int threads, double seconds) {
  envs::VectorEnv vec([&] { return envs::make_env(name); }, {num_envs, threads});
  vec.reset(0);
  const auto table = random_actions(vec.spec().num_actions, 1 << 16);
  std::vector<int> actions(num_envs);
  int64_t steps = 0, cursor = 0;
  const auto start = Clock::now();
  double elapsed = 0;
  while (elapsed < seconds) {
    for (int k = 0; k < 64; ++k) {
      for (auto& a : actions) a = table[cursor++ & 0xFFFF];
      vec.step(actions);
      steps += num_envs;
    }
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  }
  return steps / elapsed;
}

/// Gymnasium's Python implementations, measured on this machine kind (steps per second).
double python_reference_rate(const std::string& name) {
  if (name.rfind("CartPole", 0) == 0) return 136000;
  if (name == "Acrobot-v1") return 23000;
  if (name == "MountainCar-v0") return 63000;
  if (name == "CoinRun")
    return 25000;  // procgen's own C++ CoinRun at 64x64 (procgen's src/games/coinrun.cpp)
  return 0;
}

}  // namespace

void bench_envs(double seconds, int num_envs, int threads) {
  std::printf(
      "%-16s %14s %16s %10s\n", "env", "single steps/s",
      ("vec" + std::to_string(num_envs) + "x" + std::to_string(threads) + "t steps/s").c_str(),
      "vs gym-py");
  for (const auto& name : envs::env_registry().names()) {
    const double single = single_env_rate(name, seconds);
    const double vec = vector_env_rate(name, num_envs, threads, seconds);
    const double ref = python_reference_rate(name);
    std::printf("%-16s %14.0f %16.0f %9.0fx\n", name.c_str(), single, vec,
                ref > 0 ? single / ref : 0.0);
  }
  std::printf(
      "(single-threaded unless stated; random actions; gym-py figures from "
      "Gymnasium's Python environments measured on this machine kind, 2026-12)\n");
}

}  // namespace ilpo::cli

#pragma once
/// Greedy evaluation of a Method: `episodes` episodes run as one VectorEnv batch, one copy per
/// episode (copy i seeded with seed + i), each copy counted for exactly its first episode.

#include <cstdint>
#include <vector>

#include "envs/vector_env.h"
#include "ilpo/methods/method.h"

namespace ilpo::eval {

struct GreedyEvalOptions {
  int episodes = 10;
  uint64_t seed = 0;    ///< copy i is reset with seed + i
  int num_threads = 1;  ///< VectorEnv stepping threads
};

struct GreedyEvalResult {
  std::vector<double> returns;  ///< one per episode, in copy order
  std::vector<int> lengths;     ///< steps of each episode
  double mean = 0.0;
  double std = 0.0;  ///< population standard deviation (divides by the episode count)
  int episodes = 0;
};

/// Runs the episodes with `method.act_greedy` choosing every copy's action each step. Copies whose
/// episode has ended keep being stepped (the VectorEnv auto-resets them) but no longer count.
/// Throws ilpo::InputError for episodes < 1, and std::logic_error if an episode outlives the
/// environment's time limit (a broken env).
GreedyEvalResult evaluate_greedy(methods::Method& method, const envs::VectorEnv::Factory& make_env,
                                 const GreedyEvalOptions& options);

/// Mean and population standard deviation of `returns` into a result (used by evaluate_greedy).
GreedyEvalResult summarize_returns(std::vector<double> returns, std::vector<int> lengths);

}  // namespace ilpo::eval

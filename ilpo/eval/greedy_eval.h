#pragma once
/// Greedy evaluation of a Method: `episodes` episodes run as one VectorEnv batch, one copy per
/// episode (copy i seeded with seed + i), each copy counted for exactly its first episode.
/// Optionally with the ILPO authors' protocol: a uniformly random action instead of the greedy
/// one with probability `epsilon`, and episodes truncated after `max_steps` steps.

#include <cstdint>
#include <vector>

#include "envs/vector_env.h"
#include "ilpo/methods/method.h"

namespace ilpo::eval {

struct GreedyEvalOptions {
  int episodes = 10;
  uint64_t seed = 0;    ///< copy i is reset with seed + i
  int num_threads = 1;  ///< VectorEnv stepping threads
  /// Probability, at every step of every copy, that its action is uniformly random instead of
  /// the method's (the authors' code: 0.1). 0: no draws at all, the greedy evaluation exactly.
  double epsilon = 0.0;
  uint64_t epsilon_seed = 0;  ///< seed of those draws (one stream for all copies)
  /// > 0: an episode still running after this many steps ends there (truncated), its return
  /// so far counted; 0: the env's own time limit.
  int max_steps = 0;
};

struct GreedyEvalResult {
  std::vector<double> returns;  ///< one per episode, in copy order
  std::vector<int> lengths;     ///< steps of each episode
  double mean = 0.0;
  double std = 0.0;  ///< population standard deviation (divides by the episode count)
  int episodes = 0;
  int64_t decisions = 0;       ///< actions taken in the counted episodes
  int64_t random_actions = 0;  ///< of them, drawn at random (epsilon)
};

/// Runs the episodes with `method.act_greedy` choosing every copy's action each step (then the
/// epsilon draws). Copies whose episode has ended keep being stepped (the VectorEnv auto-resets
/// them) but no longer count. Throws ilpo::InputError for episodes < 1, epsilon outside [0, 1]
/// or max_steps < 0, and std::logic_error if an episode outlives the
/// environment's time limit (a broken env).
GreedyEvalResult evaluate_greedy(methods::Method& method, const envs::VectorEnv::Factory& make_env,
                                 const GreedyEvalOptions& options);

/// Mean and population standard deviation of `returns` into a result (used by evaluate_greedy).
GreedyEvalResult summarize_returns(std::vector<double> returns, std::vector<int> lengths);

}  // namespace ilpo::eval

#pragma once
/// Collects demonstrations from a (noisy) expert into a dataset on disk.

#include <cstdint>
#include <functional>
#include <string>

#include "envs/env_params.h"

namespace ilpo::data {

struct CollectOptions {
  int64_t steps = 0;    ///< collect whole episodes until at least this many steps
  double noise = 0.25;  ///< probability that a uniformly random action replaces the expert's
  uint64_t seed = 0;    ///< episode k is reset with seed + k; the noise RNG is seeded with it
  int clean_eval_episodes = 20;  ///< noise-free episodes measuring the expert's return (0: skip)
};

struct CollectSummary {
  int64_t episodes = 0;
  int64_t steps = 0;
  double mean_return = 0.0;    ///< over the recorded (noisy) episodes
  double std_return = 0.0;     ///< population standard deviation (divides by the episode count)
  double clean_return = 0.0;   ///< the noise-free expert's mean return (0 when not measured)
  int clean_episodes = 0;      ///< how many episodes clean_return averages
  int64_t random_actions = 0;  ///< steps whose action the noise drew (it may equal the expert's)
  std::string dataset_dir;
  std::string dataset_id;
};

/// Called after each recorded episode with the totals so far.
using CollectProgress = std::function<void(int64_t steps_done, int64_t episodes_done)>;

/// Runs `expert_name` on `env_name` (built with `params`) and writes the episodes to `out_dir`
/// (see DatasetWriter for the overwrite rules and the atomic replace).
///
/// Episode k is reset with seed `options.seed + k`; at every step, with probability
/// `options.noise`, a uniformly random action (drawn from an envs::Rng seeded with
/// `options.seed`) replaces the expert's. Whole episodes are recorded until the total reaches
/// `options.steps`: the last episode is never cut, so the dataset may hold up to one episode's
/// length more. Before collecting, the noise-free expert runs `clean_eval_episodes` episodes
/// reset with seeds `seed + 1'000'000 + k` (disjoint from the data's for fewer than a million
/// episodes); their mean return goes to the provenance as expert_clean_return. The dataset id
/// is "ilpo/ENV/EXPERT-noiseP-seedS".
///
/// Throws ilpo::InputError for unknown env/expert/parameters, steps < 1, noise outside [0, 1],
/// clean_eval_episodes < 0, or an output directory that cannot be written.
CollectSummary collect_demonstrations(const std::string& env_name, const envs::EnvParams& params,
                                      const std::string& expert_name, const CollectOptions& options,
                                      const std::string& out_dir, bool overwrite,
                                      const CollectProgress& progress = {});

}  // namespace ilpo::data

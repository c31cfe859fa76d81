#pragma once
/// Collects demonstrations from a (noisy) expert into a dataset on disk.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "envs/env_params.h"

namespace ilpo::data {

struct CollectOptions {
  int64_t steps = 0;    ///< collect whole episodes until at least this many steps
  double noise = 0.25;  ///< probability that a uniformly random action replaces the expert's
  uint64_t seed = 0;    ///< episode k is reset with seed + k; the noise RNG is seeded with it
  int clean_eval_episodes = 20;   ///< noise-free episodes measuring the expert's return (0: skip)
  int random_eval_episodes = 20;  ///< uniformly random episodes measuring ref_min_score (0: skip)
  /// Empty: minari_dataset_id(env, expert, noise, seed). Else it must satisfy
  /// is_minari_dataset_id (metadata_json.h).
  std::string dataset_id;
  std::vector<std::string> authors = {"ilpo"};  ///< Minari's `author`
  /// Minari's `code_permalink`; empty: "ilpo VERSION" (the command line adds the git commit).
  std::string code_permalink;
};

struct CollectSummary {
  int64_t episodes = 0;
  int64_t steps = 0;
  double mean_return = 0.0;    ///< over the recorded (noisy) episodes
  double std_return = 0.0;     ///< population standard deviation (divides by the episode count)
  double clean_return = 0.0;   ///< the noise-free expert's mean return (0 when not measured)
  int clean_episodes = 0;      ///< how many episodes clean_return averages
  double random_return = 0.0;  ///< uniformly random actions' mean return (0 when not measured)
  int random_episodes = 0;     ///< how many episodes random_return averages
  int64_t random_actions = 0;  ///< steps whose action the noise drew (it may equal the expert's)
  std::string dataset_dir;
  std::string dataset_id;
};

/// The dataset id `ilpo collect` gives, in Minari's form "ilpo/NAME-v0": NAME is the env's name
/// lower-cased without its "-vN" suffix, the expert, the noise in percent and the seed, e.g.
/// "ilpo/cartpole-scripted-noise25-seed0-v0" (noise 0.125: "noise12p5"). The id is a label:
/// env parameters and the env's version are in the provenance, not in it.
std::string minari_dataset_id(const std::string& env_name, const std::string& expert, double noise,
                              uint64_t seed);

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
/// episodes); their mean return goes to the provenance as expert_clean_return and to Minari's
/// ref_max_score. Then `random_eval_episodes` episodes of uniformly random actions (an envs::Rng
/// seeded with `seed + 2'000'000`, reset with seeds `seed + 2'000'000 + k`) give
/// random_return and ref_min_score. Neither changes the recorded episodes.
///
/// Throws ilpo::InputError for unknown env/expert/parameters, steps < 1, noise outside [0, 1],
/// clean_eval_episodes or random_eval_episodes < 0, a dataset_id Minari would refuse, or an
/// output directory that cannot be written.
CollectSummary collect_demonstrations(const std::string& env_name, const envs::EnvParams& params,
                                      const std::string& expert_name, const CollectOptions& options,
                                      const std::string& out_dir, bool overwrite,
                                      const CollectProgress& progress = {});

}  // namespace ilpo::data

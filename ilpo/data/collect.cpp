#include "ilpo/data/collect.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "envs/experts/expert.h"
#include "base/input_error.h"
#include "envs/random.h"
#include "envs/registry.h"
#include "ilpo/data/dataset_writer.h"
#include "ilpo/data/metadata_json.h"

namespace ilpo::data {

namespace {

constexpr uint64_t kCleanSeedOffset = 1'000'000;
constexpr uint64_t kRandomSeedOffset = 2'000'000;

void append_observation(const envs::Observation& obs, Episode& ep) {
  ep.observations.insert(ep.observations.end(), obs.values.begin(), obs.values.end());
  ep.pixels.insert(ep.pixels.end(), obs.pixels.begin(), obs.pixels.end());
}

/// One episode; `noise` 0 runs the clean expert (and draws nothing from `rng`); a null `expert`
/// takes uniformly random actions only.
Episode run_episode(envs::Env& env, envs::Expert* expert, uint64_t seed, double noise,
                    envs::Rng& rng, int64_t& random_actions) {
  Episode ep;
  envs::Observation obs = env.reset(seed);
  if (expert) expert->begin_episode();
  append_observation(obs, ep);
  envs::StepResult result;
  const int num_actions = env.spec().num_actions;
  while (true) {
    int action = expert ? expert->act(env, obs) : 0;
    if (!expert || (noise > 0.0 && rng.bernoulli(noise))) {
      action = rng.uniform_int(num_actions);
      ++random_actions;
    }
    env.step(action, result);
    ep.actions.push_back(action);
    ep.rewards.push_back(result.reward);
    ep.terminations.push_back(result.terminated ? 1 : 0);
    ep.truncations.push_back(result.truncated ? 1 : 0);
    append_observation(result.observation, ep);
    if (result.terminated || result.truncated) break;
    std::swap(obs, result.observation);
  }
  return ep;
}

std::string format_number(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

std::string percent_text(double noise) {
  std::ostringstream text;
  text << noise * 100.0;
  std::string s = text.str();
  std::replace(s.begin(), s.end(), '.', 'p');  // 12.5 -> 12p5: no dots in Minari's ids
  return minari_id_part(s);
}

}  // namespace

std::string minari_dataset_id(const std::string& env_name, const std::string& expert, double noise,
                              uint64_t seed) {
  return "ilpo/" + minari_id_part(env_name, /*drop_version=*/true) + "-" + minari_id_part(expert) +
         "-noise" + percent_text(noise) + "-seed" + std::to_string(seed) + "-v0";
}

CollectSummary collect_demonstrations(const std::string& env_name, const envs::EnvParams& params,
                                      const std::string& expert_name, const CollectOptions& options,
                                      const std::string& out_dir, bool overwrite,
                                      const CollectProgress& progress) {
  if (options.steps < 1)
    throw InputError("collect: --steps must be at least 1, got " + std::to_string(options.steps));
  if (!(options.noise >= 0.0 && options.noise <= 1.0))
    throw InputError("collect: --noise must lie in [0, 1], got " + format_number(options.noise));
  if (options.clean_eval_episodes < 0 || options.random_eval_episodes < 0)
    throw InputError("collect: clean_eval_episodes and random_eval_episodes must be >= 0");
  if (!options.dataset_id.empty() && !is_minari_dataset_id(options.dataset_id))
    throw InputError("collect: --dataset-id '" + options.dataset_id +
                     "' is not of Minari's form NAMESPACE/NAME-vN (letters, digits, '-', '_'; "
                     "e.g. ilpo/cartpole-scripted-noise25-seed0-v0)");

  std::unique_ptr<envs::Env> env = envs::make_env(env_name, params);
  std::unique_ptr<envs::Expert> expert = envs::make_expert(expert_name, env->spec());
  // Open the destination first, so that a bad --out fails before any simulation.
  DatasetWriter writer(out_dir, env->spec(), overwrite);

  CollectSummary summary;
  summary.dataset_dir = out_dir;
  summary.dataset_id = options.dataset_id.empty()
                           ? minari_dataset_id(env_name, expert_name, options.noise, options.seed)
                           : options.dataset_id;

  envs::Rng unused(0);
  int64_t unused_count = 0;
  double clean_sum = 0.0;
  for (int k = 0; k < options.clean_eval_episodes; ++k)
    clean_sum += run_episode(*env, expert.get(), options.seed + kCleanSeedOffset + k, 0.0, unused,
                             unused_count)
                     .total_reward();
  summary.clean_episodes = options.clean_eval_episodes;
  if (summary.clean_episodes > 0) summary.clean_return = clean_sum / summary.clean_episodes;

  envs::Rng random_rng(options.seed + kRandomSeedOffset);
  double random_sum = 0.0;
  for (int k = 0; k < options.random_eval_episodes; ++k)
    random_sum += run_episode(*env, nullptr, options.seed + kRandomSeedOffset + k, 1.0, random_rng,
                              unused_count)
                      .total_reward();
  summary.random_episodes = options.random_eval_episodes;
  if (summary.random_episodes > 0) summary.random_return = random_sum / summary.random_episodes;

  envs::Rng noise_rng(options.seed);
  double sum = 0.0, sum_sq = 0.0;
  while (summary.steps < options.steps) {
    const Episode ep =
        run_episode(*env, expert.get(), options.seed + static_cast<uint64_t>(summary.episodes),
                    options.noise, noise_rng, summary.random_actions);
    writer.add_episode(ep);
    const double ret = ep.total_reward();
    sum += ret;
    sum_sq += ret * ret;
    ++summary.episodes;
    summary.steps += ep.length();
    if (progress) progress(summary.steps, summary.episodes);
  }
  const auto n = static_cast<double>(summary.episodes);
  summary.mean_return = sum / n;
  summary.std_return =
      std::sqrt(std::max(0.0, sum_sq / n - summary.mean_return * summary.mean_return));

  DatasetProvenance provenance;
  provenance.dataset_id = summary.dataset_id;
  provenance.env_name = env_name;
  provenance.env_params = params;
  provenance.expert = expert_name;
  provenance.noise = options.noise;
  provenance.seed = options.seed;
  if (summary.clean_episodes > 0) provenance.expert_clean_return = summary.clean_return;
  provenance.clean_episodes = summary.clean_episodes;
  if (summary.random_episodes > 0) provenance.random_return = summary.random_return;
  provenance.random_episodes = summary.random_episodes;
  provenance.authors = options.authors;
  provenance.code_permalink =
      options.code_permalink.empty() ? "ilpo " + ilpo_version() : options.code_permalink;
  const std::string percent = format_number(options.noise * 100.0) + "%";
  provenance.algorithm_name = expert_name + " expert, " + percent + " uniformly random actions";
  provenance.description = env_name + " demonstrations recorded by `ilpo collect`: the " +
                           expert_name + " expert, each action replaced with probability " +
                           format_number(options.noise) +
                           " by a uniformly random one; episode k reset with seed " +
                           std::to_string(options.seed) + " + k.";
  writer.finish(provenance);
  return summary;
}

}  // namespace ilpo::data

#include "experiments/runner/reference_returns.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>

#include "envs/random.h"
#include "envs/registry.h"
#include "experiments/runner/evaluation_protocol.h"
#include "ilpo/methods/reference_methods.h"
#include "ilpo/seed_streams.h"

namespace ilpo::runner {
namespace {

/// Episodes that pin down the score's two anchors.
constexpr int kReferenceEpisodes = 100;

std::mutex g_reference_mutex;
std::map<std::string, double>& reference_memo() {
  static std::map<std::string, double> memo;
  return memo;
}
int g_evaluations = 0;

/// Everything the value depends on, as text: the env, its params, whose policy, the protocol.
std::string reference_key(const config::ExperimentConfig& config, const std::string& policy) {
  std::string key = config.env.name;
  for (const auto& [name, value] : config.env.params) key += "," + name + "=" + value;
  char protocol[96];
  std::snprintf(protocol, sizeof protocol, "|epsilon=%.17g|max_steps=%lld",
                config.schedule.eval_epsilon,
                static_cast<long long>(config.schedule.eval_max_steps));
  return key + "|" + policy + protocol;
}

double evaluate_reference(methods::Method& method, const config::ExperimentConfig& config) {
  const uint64_t seed = envs::derive_seed(0, seed_streams::kReference);
  const envs::VectorEnv::Factory make = [&config] {
    return envs::make_env(config.env.name, config.env.params);
  };
  const eval::GreedyEvalOptions options =
      evaluation_options(config.schedule, kReferenceEpisodes, seed,
                         envs::derive_seed(seed, seed_streams::kEvalRandomActions));
  ++g_evaluations;
  return eval::evaluate_greedy(method, make, options).mean;
}

bool has_expert(const config::ExperimentConfig& config) {
  const auto experts = envs::expert_names(config.env.name);
  return std::find(experts.begin(), experts.end(), config.demos.expert) != experts.end();
}

}  // namespace

double random_reference_return(const config::ExperimentConfig& config) {
  std::lock_guard<std::mutex> lock(g_reference_mutex);
  const std::string key = reference_key(config, "random");
  const auto found = reference_memo().find(key);
  if (found != reference_memo().end()) return found->second;
  const int actions = envs::make_env(config.env.name, config.env.params)->spec().num_actions;
  methods::RandomMethod random(actions, envs::derive_seed(0, seed_streams::kReference));
  return reference_memo()[key] = evaluate_reference(random, config);
}

std::optional<double> expert_reference_return(const config::ExperimentConfig& config) {
  if (!has_expert(config)) return std::nullopt;
  std::lock_guard<std::mutex> lock(g_reference_mutex);
  const std::string key = reference_key(config, "expert:" + config.demos.expert);
  const auto found = reference_memo().find(key);
  if (found != reference_memo().end()) return found->second;
  methods::ExpertMethod expert(config.demos.expert,
                               envs::make_env(config.env.name, config.env.params)->spec());
  return reference_memo()[key] = evaluate_reference(expert, config);
}

void preload_reference_returns(const config::ExperimentConfig& config) {
  random_reference_return(config);
  // Under the greedy protocol a run with demonstrations takes the dataset's clean expert return
  // when it has one; computing the expert's here could then be wasted, but never wrong.
  if (!(config.uses_demonstrations() && greedy_protocol(config.schedule)))
    expert_reference_return(config);
}

int reference_evaluations_run() {
  std::lock_guard<std::mutex> lock(g_reference_mutex);
  return g_evaluations;
}

}  // namespace ilpo::runner

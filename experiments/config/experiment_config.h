#pragma once
/// The typed form of an experiment config: what the runner needs, in plain structs. Built from a
/// validated ConfigTree; nothing below experiments/ ever sees YAML.

#include <any>
#include <cstdint>
#include <string>
#include <vector>

#include "envs/env_params.h"
#include "experiments/config/config_tree.h"
#include "ilpo/methods/method_registry.h"

namespace ilpo::config {

struct EnvConfig {
  std::string name;
  envs::EnvParams params;
};

struct DemoConfig {
  std::string path;  ///< existing dataset; empty: generate into cache_dir
  std::string expert;
  int64_t steps = 0;
  double noise = 0.0;
  uint64_t seed = 0;
  std::string cache_dir;
  double validation_fraction = 0.1;
};

struct ScheduleConfig {
  int64_t interactions = 0;
  int64_t eval_every = 0;
  int eval_episodes = 0;
  /// Probability of a uniformly random action at each evaluation step (0: greedy evaluation).
  double eval_epsilon = 0.0;
  /// > 0: evaluation episodes end (truncated) after this many steps; 0: the env's own limit.
  int64_t eval_max_steps = 0;
  /// > 0: every evaluation also runs this many greedy episodes (no random actions, the env's own
  /// limit), recorded as the metrics greedy_return_mean and greedy_return_std; 0: none.
  int greedy_eval_episodes = 0;
  /// > 0: online-phase episodes end (truncated) after this many steps; 0: the env's own limit.
  int64_t train_episode_steps = 0;
  /// End the online-phase episode at every evaluation after the first, so training episodes
  /// last at most eval_every steps and start where evaluations happen (the authors' code).
  bool reset_at_eval = false;
};

struct ExperimentConfig {
  std::string name;
  std::string method;
  std::vector<uint64_t> seeds;
  EnvConfig env;
  DemoConfig demos;
  ScheduleConfig schedule;
  /// Several seeds' offline phases trained as one batched network, for methods that can
  /// (MethodRegistration::train_offline_jointly): "true", "false", or "auto" (only when `device`
  /// resolves to something other than the CPU).
  std::string ensemble = "auto";
  methods::CommonSettings common;  ///< the keys net, threads and device, which every method reads

  /// The method's registration (the registry keeps it in place) and its option struct, read
  /// from its section; the seed is filled per run by its factory.
  const methods::MethodRegistration* registration = nullptr;
  std::any method_options;
  /// From the keys the registration names: a saved offline phase to load instead of training
  /// (empty: none), and whether the first seed's offline phase serves every seed.
  std::string offline_checkpoint;
  bool share_offline = false;

  /// The method's options as their struct (std::bad_any_cast for another method's type).
  template <class Options>
  const Options& options() const {
    return methods::options_as<Options>(method_options);
  }
  bool uses_demonstrations() const {
    return registration->demonstrations != methods::DemonstrationUse::None;
  }
};

/// Converts a validated tree; `default_name` is used when the config's name is empty. Checks
/// what the per-key validation cannot (the env exists, its parameters are valid, the expert
/// exists for it, the chosen method's options are consistent) and throws ilpo::InputError naming
/// the config's source.
ExperimentConfig to_experiment_config(const ConfigTree& tree, const std::string& default_name);

}  // namespace ilpo::config

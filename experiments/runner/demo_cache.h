#pragma once
/// Finds the demonstrations a config asks for: an explicit dataset path, or a dataset generated
/// once per (env, params, expert, steps, noise, seed) under the cache directory and reused by
/// every later run with the same settings. Generation holds an exclusive lock file, so two
/// processes that need the same dataset at once generate it once. A generation killed midway
/// leaves DIR.partial-PID; the next use of DIR removes it (its PID gone, DIR's lock held).

#include <string>

#include "experiments/config/experiment_config.h"

namespace ilpo::runner {

/// The directory name a generated dataset is cached under, e.g.
/// "CartPole-v1-scripted-steps50000-noise0.25-seed0", with "-obsN" after it when the env's
/// observation_revision N is above 0.
std::string demo_cache_name(const config::EnvConfig& env, const config::DemoConfig& demos);

/// Returns the dataset directory, generating it first when needed.
std::string resolve_demonstrations(const config::ExperimentConfig& config);

}  // namespace ilpo::runner

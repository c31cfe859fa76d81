#pragma once
/// Builds the Method a config names, for one seed.

#include <memory>

#include "experiments/config/experiment_config.h"
#include "experiments/runner/run_demonstrations.h"
#include "ilpo/methods/method.h"

namespace ilpo::runner {

/// Whether the method learns from the demonstrations (so they must be loaded).
bool method_uses_demonstrations(const std::string& method);

/// `demos` may be empty for methods that do not use demonstrations.
std::unique_ptr<methods::Method> make_method(const config::ExperimentConfig& config,
                                             const envs::EnvSpec& spec,
                                             const RunDemonstrations& demos, uint64_t seed,
                                             const std::string& run_dir);

}  // namespace ilpo::runner

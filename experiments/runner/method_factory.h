#pragma once
/// Builds the Method a config names, for one seed, through its registration.

#include <memory>

#include "experiments/config/experiment_config.h"
#include "experiments/runner/run_demonstrations.h"
#include "ilpo/methods/method.h"

namespace ilpo::runner {

/// `demos` may be empty for methods that do not use demonstrations.
std::unique_ptr<methods::Method> make_method(const config::ExperimentConfig& config,
                                             const envs::EnvSpec& spec,
                                             const RunDemonstrations& demos, uint64_t seed);

}  // namespace ilpo::runner

#pragma once
/// Generates, in the sweep process and before any run starts, every distinct demonstration
/// dataset that the given run configs need, so parallel runs only ever read them. The demo cache
/// locks each dataset, so shards starting at once still generate each one once.

#include <vector>

#include "experiments/config/experiment_config.h"

namespace ilpo::sweep {

/// Returns how many distinct datasets the configs use.
size_t prepare_demonstrations(const std::vector<config::ExperimentConfig>& configs);

}  // namespace ilpo::sweep

#pragma once
/// A config as `ilpo run` and `ilpo config show` name it on the command line: a file (or the
/// built-in defaults) and `--set` overrides.

#include <string>
#include <vector>

#include "experiments/config/config_tree.h"
#include "experiments/config/experiment_config.h"

namespace ilpo::cli {

struct ConfigArguments {
  std::string config_path;  ///< empty: the built-in defaults
  std::vector<std::string> overrides;
};

/// The config file (or the built-in defaults) with its bases and --set overrides applied.
config::ConfigTree resolve_config_tree(const ConfigArguments& args, config::SweepBlock sweep);
/// Validates the tree as a run; an unnamed config is named after its file.
config::ExperimentConfig to_experiment(const ConfigArguments& args, const config::ConfigTree& tree);

}  // namespace ilpo::cli

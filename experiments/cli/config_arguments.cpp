#include "experiments/cli/config_arguments.h"

#include <filesystem>

namespace ilpo::cli {

config::ConfigTree resolve_config_tree(const ConfigArguments& args, config::SweepBlock sweep) {
  config::ConfigTree tree = args.config_path.empty()
                                ? config::ConfigTree()
                                : config::ConfigTree::load_file(args.config_path, sweep);
  for (const auto& assignment : args.overrides) tree.apply_override(assignment);
  return tree;
}

config::ExperimentConfig to_experiment(const ConfigArguments& args,
                                       const config::ConfigTree& tree) {
  const std::string stem = args.config_path.empty()
                               ? "default"
                               : std::filesystem::path(args.config_path).stem().string();
  return config::to_experiment_config(tree, stem);
}

}  // namespace ilpo::cli

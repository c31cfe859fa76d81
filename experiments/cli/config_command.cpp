// `ilpo config describe [--markdown]` and `ilpo config show CONFIG.yaml [--set key=value ...]`.
#include <cstdio>
#include <memory>

#include <yaml-cpp/yaml.h>

#include "experiments/cli/commands.h"
#include "experiments/cli/config_arguments.h"
#include "experiments/config/config_schema.h"

namespace ilpo::cli {

namespace {

void show(const ConfigArguments& args) {
  const config::ConfigTree tree = resolve_config_tree(args, config::SweepBlock::Extract);
  to_experiment(args, tree);  // validated as `ilpo run` would
  std::fputs(tree.to_yaml().c_str(), stdout);
  if (!tree.sweep_block().IsNull()) {
    YAML::Emitter out;
    out << YAML::BeginMap << YAML::Key << "sweep" << YAML::Value << tree.sweep_block()
        << YAML::EndMap;
    std::printf("%s\n", out.c_str());
  }
}

}  // namespace

void add_config_command(CLI::App& app) {
  auto* config_cmd = app.add_subcommand("config", "experiment config keys");
  config_cmd->require_subcommand(1);
  auto markdown = std::make_shared<bool>(false);
  auto* describe =
      config_cmd->add_subcommand("describe", "print every key with type, default, range, meaning");
  describe->add_flag("--markdown", *markdown, "as the Markdown table of docs/config.md");
  describe->callback(
      [markdown] { std::fputs(config::describe_schema(*markdown).c_str(), stdout); });
  auto shown = std::make_shared<ConfigArguments>();
  auto* show_cmd = config_cmd->add_subcommand(
      "show", "print a config as a run resolves it: its bases, --set overrides and defaults");
  show_cmd->add_option("config", shown->config_path, "YAML experiment config")->required();
  show_cmd->add_option("--set", shown->overrides, "override a key, as for ilpo run");
  show_cmd->callback([shown] { show(*shown); });
}

}  // namespace ilpo::cli

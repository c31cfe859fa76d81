// `ilpo run CONFIG.yaml [--set key=value ...] [--out DIR]` and `ilpo config describe`.
#include <cstdio>
#include <filesystem>

#include <spdlog/spdlog.h>

#include "experiments/cli/commands.h"
#include "experiments/config/config_schema.h"
#include "experiments/config/config_tree.h"
#include "experiments/config/experiment_config.h"
#include "experiments/runner/experiment_runner.h"

namespace ilpo::cli {

namespace {

struct RunArgs {
  std::string config_path;
  std::vector<std::string> overrides;
  std::string out_dir;
};

void run(const RunArgs& args) {
  config::ConfigTree tree = args.config_path.empty()
                                ? config::ConfigTree()
                                : config::ConfigTree::load_file(args.config_path);
  for (const auto& assignment : args.overrides) tree.apply_override(assignment);
  const std::string stem = args.config_path.empty()
                               ? "default"
                               : std::filesystem::path(args.config_path).stem().string();
  const config::ExperimentConfig experiment = config::to_experiment_config(tree, stem);
  const std::string out = args.out_dir.empty() ? "runs/" + experiment.name : args.out_dir;
  spdlog::info("{}: {} on {}, seeds {}, results in {}", experiment.name, experiment.method,
               experiment.env.name, experiment.seeds.size(), out);
  const auto result = runner::run_experiment(experiment, tree.to_yaml(), out);
  std::printf("%s: %zu seed(s) of %s on %s (expert %.1f, random %.1f)\n", experiment.name.c_str(),
              result.summaries.size(), experiment.method.c_str(), experiment.env.name.c_str(),
              result.expert_return, result.random_return);
  for (const auto& s : result.summaries) std::printf("  %s\n", runner::describe(s).c_str());
  std::printf("curves: %s/curves.csv\n", out.c_str());
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* cmd =
      app.add_subcommand("run", "run an experiment config: every seed, learning curves as CSV");
  cmd->add_option("config", args->config_path,
                  "YAML experiment config (omitted: built-in defaults)");
  cmd->add_option("--set", args->overrides,
                  "override a key: --set ilpo.epochs=3 --set seeds=[1,2]");
  cmd->add_option("--out", args->out_dir, "results directory (default runs/NAME)");
  cmd->callback([args] { run(*args); });

  auto* config_cmd = app.add_subcommand("config", "experiment config keys");
  config_cmd->require_subcommand(1);
  auto markdown = std::make_shared<bool>(false);
  auto* describe =
      config_cmd->add_subcommand("describe", "print every key with type, default, range, meaning");
  describe->add_flag("--markdown", *markdown, "as the Markdown table of docs/config.md");
  describe->callback(
      [markdown] { std::fputs(config::describe_schema(*markdown).c_str(), stdout); });
}

}  // namespace ilpo::cli

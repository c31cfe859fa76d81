// `ilpo run CONFIG.yaml [--set key=value ...] [--out DIR]`.
// `ilpo run` exits with 0 when every seed finished, 2 for bad input or output that cannot be
// written, 3 when a method diverged, 130 / 143 after SIGINT / SIGTERM (the run resumes when the
// same command is run again) and 1 for anything else; run.json in the results directory says
// which and why.
#include <cstdio>
#include <filesystem>

#include <spdlog/spdlog.h>

#include "experiments/cli/commands.h"
#include "experiments/cli/config_arguments.h"
#include "experiments/config/config_tree.h"
#include "experiments/config/experiment_config.h"
#include "experiments/runner/experiment_runner.h"
#include "experiments/runner/interrupt.h"
#include "ilpo/methods/divergence.h"

namespace ilpo::cli {

namespace {

struct RunArgs : ConfigArguments {
  std::string out_dir;
  bool overwrite = false;
};

/// `ilpo run`'s exit status when a method diverged (a NaN or infinite loss or return).
constexpr int kDivergedExitStatus = 3;

void run(const RunArgs& args) {
  const config::ConfigTree tree = resolve_config_tree(args, config::SweepBlock::Reject);
  const config::ExperimentConfig experiment = to_experiment(args, tree);
  const std::string out = args.out_dir.empty() ? "runs/" + experiment.name : args.out_dir;
  spdlog::info("{}: {} on {}, seeds {}, results in {}", experiment.name, experiment.method,
               experiment.env.name, experiment.seeds.size(), out);
  runner::install_interrupt_handlers();
  runner::ExperimentResult result;
  try {
    result = runner::run_experiment(experiment, tree.to_yaml(), out,
                                    {args.config_path, args.overrides, args.overwrite});
  } catch (const runner::Interrupted& e) {
    std::fprintf(stderr,
                 "ilpo: %s: complete rows kept in %s; run the same command again to resume\n",
                 e.what(), out.c_str());
    set_exit_status(e.exit_status());
    return;
  } catch (const methods::DivergenceError& e) {
    std::fprintf(stderr, "ilpo: diverged: %s (recorded in %s/run.json)\n", e.what(), out.c_str());
    set_exit_status(kDivergedExitStatus);
    return;
  }
  std::printf("%s: %zu seed(s) of %s on %s (expert %.1f, random %.1f)\n", experiment.name.c_str(),
              result.summaries.size(), experiment.method.c_str(), experiment.env.name.c_str(),
              result.expert_return, result.random_return);
  for (const auto& s : result.summaries) std::printf("  %s\n", runner::describe(s).c_str());
  std::printf("curves: %s/curves.csv\n", out.c_str());
}

/// The config as a run would resolve it (bases, overrides and defaults), and its sweep block.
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
  cmd->add_flag("--overwrite", args->overwrite,
                "remove the results of another config, seeds or dataset in --out first (without: "
                "refused; the same config resumes)");
  cmd->callback([args] { run(*args); });
}

}  // namespace ilpo::cli

#include "experiments/cli/collect_command.h"
#include "experiments/runner/progress_line.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "envs/env_params.h"
#include "base/input_error.h"
#include "experiments/cli/cli_checks.h"
#include "experiments/runner/run_record.h"
#include "ilpo/data/collect.h"
#include "ilpo/data/metadata_json.h"

namespace ilpo::cli {

namespace {

struct CollectArgs {
  std::string env;
  std::vector<std::string> env_params;
  std::string expert = "scripted";
  int64_t steps = 0;
  double noise = 0.25;
  uint64_t seed = 0;
  int clean_episodes = 20;
  int random_episodes = 20;
  std::string dataset_id;
  std::vector<std::string> authors;
  std::string code_permalink;
  std::string out;
  bool overwrite = false;
};

void run_collect(const CollectArgs& args) {
  envs::EnvParams params;
  for (const std::string& text : args.env_params)
    for (const auto& [key, value] : envs::parse_env_params(text)) params[key] = value;
  if (args.steps < 1) throw InputError("collect: --steps must be at least 1");

  data::CollectOptions options;
  options.steps = args.steps;
  options.noise = args.noise;
  options.seed = args.seed;
  options.clean_eval_episodes = args.clean_episodes;
  options.random_eval_episodes = args.random_episodes;
  options.dataset_id = args.dataset_id;
  if (!args.authors.empty()) options.authors = args.authors;
  options.code_permalink =
      args.code_permalink.empty() ? runner::default_code_permalink() : args.code_permalink;

  runner::ProgressLine progress("collect " + args.env, args.steps, "steps");
  const data::CollectSummary s =
      data::collect_demonstrations(args.env, params, args.expert, options, args.out, args.overwrite,
                                   [&](int64_t steps, int64_t episodes) {
                                     progress.update(steps, std::to_string(episodes) + " episodes");
                                   });
  progress.finish(s.steps, std::to_string(s.episodes) + " episodes");

  std::printf("wrote %s (%s): %lld episodes, %lld steps\n", s.dataset_dir.c_str(),
              s.dataset_id.c_str(), static_cast<long long>(s.episodes),
              static_cast<long long>(s.steps));
  std::printf("return %.2f \u00b1 %.2f per episode (noise %g, %.1f%% random actions)",
              s.mean_return, s.std_return, args.noise,
              100.0 * static_cast<double>(s.random_actions) / static_cast<double>(s.steps));
  if (s.clean_episodes > 0)
    std::printf("; expert's clean return %.2f (%d episodes)", s.clean_return, s.clean_episodes);
  else
    std::printf("; expert's clean return not measured");
  if (s.random_episodes > 0)
    std::printf("; random actions' return %.2f (%d episodes)\n", s.random_return,
                s.random_episodes);
  else
    std::printf("; random actions' return not measured\n");
}

}  // namespace

void add_collect_command(CLI::App& app) {
  auto args = std::make_shared<CollectArgs>();
  CLI::App* cmd = app.add_subcommand(
      "collect", "Record an expert's demonstrations (with random-action noise) into a dataset");
  cmd->add_option("--env", args->env, "Environment name (see `ilpo envs list`)")->required();
  cmd->add_option("--env-param", args->env_params, "Environment parameters, k=v,... (repeatable)")
      ->allow_extra_args(false);
  cmd->add_option("--expert", args->expert, "Expert name")->capture_default_str();
  cmd->add_option("--steps", args->steps,
                  "Record whole episodes until at least this many steps (the last is not cut)")
      ->required();
  cmd->add_option("--noise", args->noise,
                  "Probability that a uniformly random action replaces the expert's")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Episode k is reset with seed+k; seeds the noise too")
      ->check(kSeed)
      ->capture_default_str();
  cmd->add_option("--clean-episodes", args->clean_episodes,
                  "Noise-free episodes measuring the expert's return, Minari's ref_max_score "
                  "(0: skip)")
      ->check(kNonNegative)
      ->capture_default_str();
  cmd->add_option("--random-episodes", args->random_episodes,
                  "Episodes of uniformly random actions measuring Minari's ref_min_score (0: skip)")
      ->check(kNonNegative)
      ->capture_default_str();
  cmd->add_option("--dataset-id", args->dataset_id,
                  "Minari dataset id NAMESPACE/NAME-vN (default: "
                  "ilpo/ENV-EXPERT-noisePERCENT-seedS-v0)");
  cmd->add_option("--author", args->authors, "Minari's author field (repeatable; default: ilpo)");
  cmd->add_option("--code-permalink", args->code_permalink,
                  "Minari's code_permalink (default: ilpo's version and git commit)");
  cmd->add_option("--out", args->out, "Dataset directory to create")->required();
  cmd->add_flag("--overwrite", args->overwrite, "Replace an existing dataset directory");
  cmd->callback([args] { run_collect(*args); });
}

}  // namespace ilpo::cli

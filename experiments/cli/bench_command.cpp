// `ilpo bench envs` and `ilpo bench train` on the command line.
#include <memory>

#include "experiments/cli/bench_subcommands.h"
#include "experiments/cli/cli_checks.h"
#include "experiments/cli/commands.h"

namespace ilpo::cli {

void add_bench_command(CLI::App& app) {
  auto* bench = app.add_subcommand("bench", "benchmarks (speed figures, never timed tests)");
  bench->require_subcommand(1);
  auto* envs_cmd = bench->add_subcommand("envs", "environment steps per second");
  auto seconds = std::make_shared<double>(1.0);
  auto num_envs = std::make_shared<int>(16);
  auto threads = std::make_shared<int>(1);
  envs_cmd->add_option("--seconds", *seconds, "measuring time per figure")->check(kPositive);
  envs_cmd->add_option("--num-envs", *num_envs, "copies in the vectorised figure")
      ->check(kPositive);
  envs_cmd->add_option("--threads", *threads, "worker threads of the vectorised figure")
      ->check(kPositive);
  envs_cmd->callback([=] { bench_envs(*seconds, *num_envs, *threads); });

  auto* train_cmd = bench->add_subcommand(
      "train", "step-1 gradient steps, step-2 interactions, evaluation, the seed ensemble");
  auto train = std::make_shared<TrainBenchOptions>();
  train_cmd->add_option("--json", train->json, "also write the figures as JSON records here");
  train_cmd->add_option("--threads", train->threads, "LibTorch and OpenBLAS threads")
      ->check(kPositive);
  train_cmd->add_option("--reps", train->reps, "repetitions per figure (the median is reported)")
      ->check(kPositive);
  train_cmd->add_option("--steps", train->steps, "gradient steps or interactions per repetition")
      ->check(kPositive);
  train_cmd->add_option("--ensemble", train->ensemble, "seeds in the ensemble figure (0: skip it)")
      ->check(kNonNegative);
  train_cmd
      ->add_option("--only", train->only,
                   "figure groups to run (default all): step1, classifiers, conv, online, "
                   "ensemble")
      ->delimiter(',')
      ->check(CLI::IsMember({"step1", "classifiers", "conv", "online", "ensemble"}));
  train_cmd->callback([=] { bench_train(*train); });
}

}  // namespace ilpo::cli

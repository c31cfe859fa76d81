#pragma once
/// Runs one experiment config: every seed of one method on one environment, writing into the
/// results directory
///   config.yaml   the resolved config (every default filled in)
///   curves.csv    one row per evaluation of every seed (rewritten atomically after each)
///   summary.csv   one row per seed: final and best return, interactions to the expert's return
///   seed_S/       per-seed checkpoints (methods that have networks)

#include <string>
#include <vector>

#include "experiments/config/experiment_config.h"
#include "experiments/runner/learning_curve.h"

namespace ilpo::runner {

struct ExperimentResult {
  std::vector<CurveRow> rows;
  std::vector<RunSummary> summaries;
  double expert_return = 0.0;  ///< NaN when the env has no expert to measure
  double random_return = 0.0;
};

/// `resolved_yaml` is written as config.yaml. Throws ilpo::InputError for bad input (datasets,
/// unwritable output) before any result is written where it can.
ExperimentResult run_experiment(const config::ExperimentConfig& config,
                                const std::string& resolved_yaml, const std::string& out_dir);

}  // namespace ilpo::runner

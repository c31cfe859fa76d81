#pragma once
/// Runs one experiment config: every seed of one method on one environment, writing into the
/// results directory
///   run.json      the run record (run_record.h): status, build, dataset checksum, host, times
///   config.yaml   the resolved config (every default filled in)
///   curves.csv    one row per evaluation of every seed (rewritten atomically after each)
///   summary.csv   one row per finished seed: final and best return, interactions to the expert
///   seed_S/       per-seed checkpoints (methods that have networks); a method that saves its
///                 offline phase (MethodRegistration::offline_checkpoint_file, ILPO's
///                 ilpo_step1.pt) writes it as soon as that phase ends, the rest when the seed
///                 finishes
/// Every file is written to a temporary name and renamed, so each only ever holds complete rows.
///
/// How a run ends (the `ilpo run` exit status in brackets): finished (0); bad input found before
/// anything is written, or any file that cannot be written (2, InputError); SIGINT or SIGTERM,
/// polled between interactions, between step-1 epochs and between phases (130 / 143,
/// Interrupted); a method's DivergenceError or a non-finite evaluation return (3); anything else
/// (1). Except for bad input found up front, run.json records the status and a one-line reason,
/// and the exception is rethrown for the command line to report. A diverged seed stops the run:
/// later seeds are not started.
///
/// Resume rule. A run into a directory whose run.json belongs to the same run — the same
/// resolved config.yaml text, the same seeds and (when demonstrations are used) the same dataset
/// checksum — continues it instead of starting afresh:
///   - seeds listed in finished_seeds keep their rows of curves.csv and summary.csv and are not
///     run again;
///   - an unfinished seed whose saved offline phase this run wrote (step1_saved_seeds; ILPO's
///     seed_S/ilpo_step1.pt) loads it (Method::load_offline_from) instead of training it again,
///     then runs the online phase from its start; its partial rows are dropped.
/// ILPO's step 2 draws only from its own seeded streams (exploration, replay) and its networks
/// are initialised before step 1, so a resumed seed's curve equals an uninterrupted one in every
/// column but wall_seconds. A saved offline phase that does not load is trained again. A directory
/// whose run.json belongs to another config, seeds or dataset is refused (exit 2) unless
/// RunContext::overwrite, which removes that run's files first; one without a readable run.json
/// starts afresh and trusts none of the old checkpoints. While a run writes its directory it
/// holds DIR/run.lock, and a second run into the same directory is refused.

#include <cstdint>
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
  std::vector<uint64_t> resumed_seeds;  ///< finished seeds taken over from an earlier run
};

/// Where the config came from, recorded in run.json.
struct RunContext {
  std::string source_config_path;  ///< "" for the built-in defaults
  std::vector<std::string> overrides;
  /// Results of another config in the output directory are removed first instead of refused.
  bool overwrite = false;
};

/// `resolved_yaml` is written as config.yaml. Throws ilpo::InputError for bad input (datasets,
/// unwritable output) before any result is written where it can; see above for the rest.
ExperimentResult run_experiment(const config::ExperimentConfig& config,
                                const std::string& resolved_yaml, const std::string& out_dir,
                                const RunContext& context = {});

}  // namespace ilpo::runner

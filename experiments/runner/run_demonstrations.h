#pragma once
/// The demonstrations a run's method learns from, found (or generated) and checked before the
/// run writes anything, so that a bad dataset leaves no results behind.

#include <optional>
#include <string>
#include <vector>

#include "envs/env_spec.h"
#include "experiments/config/experiment_config.h"
#include "ilpo/data/transitions.h"

namespace ilpo::runner {

struct RunDemonstrations {
  std::string dataset_dir;
  std::string dataset_id;
  /// In memory. When `streamed`, `split.train` is empty: ILPO's step 1 reads the training
  /// episodes from the file in minibatches, and only a bounded sample of the validation
  /// episodes is held here for the diagnostics.
  data::TransitionSplit split;
  bool streamed = false;
  std::vector<int64_t> streamed_train_episodes;  ///< which episodes step 1 streams, when streamed
  std::optional<double> expert_clean_return;
};

/// Frames of the validation sample of a streamed image dataset are held as floats; this bounds
/// the sample (about 650 transitions at 64 x 64 x 3, 160 at 128 x 128 x 3).
constexpr int64_t kStreamedValidationBytes = 64 << 20;

/// Resolves the config's dataset (generating it when needed) and checks that it was recorded on
/// `spec`'s environment with the same spaces. Then it loads the dataset, except for ILPO on
/// images, which streams step 1 from the file: there it checks the training episodes and loads
/// only the validation sample. BC and BCO always train from memory. Throws ilpo::InputError
/// naming the dataset.
RunDemonstrations load_run_demonstrations(const config::ExperimentConfig& config,
                                          const envs::EnvSpec& spec);

/// Reads into this process's memo (dataset_memo.h) what load_run_demonstrations and the run
/// record will read for `config`: the dataset (unless it is streamed) and its checksum. A sweep
/// calls it before forking its runs, which then share what it read.
void preload_run_demonstrations(const config::ExperimentConfig& config);

}  // namespace ilpo::runner

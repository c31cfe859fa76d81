#pragma once
/// The runner's entry point to the step-1 ensemble: step 1 of ILPO for several seeds at once,
/// each seed's model built and trained exactly as IlpoMethod(options with that seed) would build
/// and train it (same initial weights, same shuffling stream), and handed back in a form that
/// IlpoMethod adopts without change: write it with write_step1_checkpoint and set
/// IlpoOptions::step1_checkpoint to the path for that seed's run.

#include <cstdint>
#include <string>
#include <vector>

#include "envs/env_spec.h"
#include "ilpo/data/transitions.h"
#include "ilpo/ensemble/step1_ensemble_trainer.h"
#include "ilpo/methods/ilpo/ilpo_options.h"
#include "ilpo/methods/ilpo/step1_summary.h"
#include "ilpo/nets/latent_model.h"

namespace ilpo::ensemble {

/// One seed's step 1.
struct TrainedStep1 {
  uint64_t seed = 0;
  nets::LatentModel model{nullptr};  ///< E_p, G, π and the standardisers, in eval mode
  methods::Step1Summary summary;     ///< as IlpoMethod::step1_summary() would report it
  std::vector<methods::Step1EpochStats> history;
  /// Empty when the run's losses stayed finite; otherwise the reason, for the runner to record
  /// as that seed's methods::DivergenceError (the other seeds are unaffected).
  std::string divergence;
};

/// Trains step 1 for every seed in `seeds` (distinct, at least one) with the step-1 fields of
/// `base` (its seed is ignored). Sets LibTorch's thread count to base.threads and reseeds
/// LibTorch's generator, as IlpoMethod's constructor does. Throws ilpo::InputError for bad
/// options, an empty or repeated seed list, a conv network, a set step1_checkpoint (nothing to
/// train), or an observation space the MLP cannot read. `on_epoch` is called after every
/// epoch for every seed (copy k is seeds[k]); what it throws ends the training.
std::vector<TrainedStep1> train_step1_ensemble(const methods::IlpoOptions& base,
                                               const std::vector<uint64_t>& seeds,
                                               const envs::EnvSpec& spec,
                                               const data::TransitionSplit& demonstrations,
                                               const EnsembleEpochCallback& on_epoch = {});

/// Writes `trained` as `dir`/ilpo_step1.pt (IlpoMethod::kStep1CheckpointFile; `dir` must exist)
/// and returns the path, ready for IlpoOptions::step1_checkpoint. Throws ilpo::InputError when the
/// file cannot be written, and methods::DivergenceError for a seed that diverged.
std::string write_step1_checkpoint(const TrainedStep1& trained, const std::string& dir);

}  // namespace ilpo::ensemble

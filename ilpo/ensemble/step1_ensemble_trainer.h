#pragma once
/// ILPO step 1 for K seeds at once: the K LatentModels are stacked (StackedLatentModel) and
/// trained by one batched gradient step per batch, with one Adam over the stacked parameters
/// (Adam is elementwise, so that is K independent Adams with the same step count). Each copy k
/// keeps everything a single methods::Step1Trainer would have: its own initial weights, its own
/// data order (Fisher-Yates driven by envs::Rng(shuffle_seeds[k]), reshuffled every epoch), its
/// own losses and history. Trained this way, copy k ends where Step1Trainer(models[k], options
/// with seed shuffle_seeds[k]) ends, to float rounding.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ilpo/common/flat_adam.h"
#include "ilpo/data/transitions.h"
#include "ilpo/ensemble/stacked_latent_model.h"
#include "ilpo/ensemble/stacked_step1_losses.h"
#include "ilpo/methods/ilpo/step1_summary.h"
#include "ilpo/methods/ilpo/step1_trainer.h"
#include "ilpo/nets/latent_model.h"

namespace ilpo::ensemble {

/// Called after every epoch with the copy's index and that copy's numbers (seconds: the wall
/// time of the whole ensemble's epoch).
using EnsembleEpochCallback = std::function<void(int64_t copy, const methods::Step1EpochStats&)>;

class Step1EnsembleTrainer {
 public:
  /// `models` (same options, same device, already holding their initial weights) train with the
  /// shared fields of `options` (epochs, batch_size, adam, normalize, eval_batch_size; its seed is
  /// ignored) and copy k shuffles with `shuffle_seeds[k]`. Throws ilpo::InputError for mismatched
  /// sizes or models that cannot be stacked. Calls keep_freed_memory_mapped() (process-wide).
  Step1EnsembleTrainer(std::vector<nets::LatentModel> models, methods::Step1Options options,
                       std::vector<uint64_t> shuffle_seeds);

  /// Fits every model's standardisers to `train` (when normalising; all copies see the same
  /// data, so they get the same statistics), trains options.epochs epochs and writes the trained
  /// weights back into the models. Returns one summary per copy (its seed field is left 0 for
  /// the caller to fill). A copy whose epoch losses are not finite is recorded in divergence()
  /// and keeps training with the others (its numbers cannot affect theirs). Throws
  /// ilpo::InputError when `train` has fewer rows than one batch.
  std::vector<methods::Step1Summary> fit(const data::Transitions& train,
                                         const data::Transitions& validation,
                                         const EnsembleEpochCallback& on_epoch = {});

  /// One gradient step for every copy on model-coordinate batches K x B x ...; returns the
  /// losses (K each), detached.
  StackedStep1Losses step(const torch::Tensor& model_states, const torch::Tensor& model_deltas);

  /// Writes the stacked weights into the models (fit does this at its end).
  void write_back();

  const std::vector<nets::LatentModel>& models() const { return models_; }
  const std::vector<methods::Step1EpochStats>& history(int64_t copy) const {
    return history_[static_cast<size_t>(copy)];
  }
  /// Empty while copy k's losses are finite; otherwise what went non-finite, and when.
  const std::string& divergence(int64_t copy) const {
    return divergence_[static_cast<size_t>(copy)];
  }
  int64_t copies() const { return static_cast<int64_t>(models_.size()); }
  int64_t steps() const { return steps_; }

 private:
  std::vector<nets::LatentModel> models_;
  methods::Step1Options options_;
  std::vector<uint64_t> shuffle_seeds_;
  std::unique_ptr<StackedLatentModel> stacked_;
  std::unique_ptr<common::FlatAdam> optimizer_;
  /// On the CPU, one hand-written step-1 pass per copy over its slice of the stacked parameters
  /// (options.fused_mlp_kernel); empty: the batched autograd pass. Bound to kernel_batch_ rows.
  std::vector<methods::MlpStep1Kernel> kernels_;
  int64_t kernel_batch_ = 0;
  bool kernel_supported_ = false;
  std::vector<std::vector<methods::Step1EpochStats>> history_;
  std::vector<std::string> divergence_;
  int64_t steps_ = 0;
};

}  // namespace ilpo::ensemble

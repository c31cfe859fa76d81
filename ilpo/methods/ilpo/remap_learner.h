#pragma once
/// Step 2's learner for the action remapping network π_ξ(a | z, E_a(s)): a buffer of
/// (state, closest latent, action taken) rows and one cross-entropy minibatch step per call to
/// `update` once the buffer holds a batch.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <torch/types.h>

#include "envs/random.h"
#include "ilpo/common/adam_config.h"
#include "ilpo/common/flat_adam.h"
#include "ilpo/nets/action_remap.h"

namespace ilpo::methods {

struct RemapLearnerOptions {
  int64_t batch_size = 32;  ///< rows per update; updates start once the buffer holds this many
  common::AdamConfig adam{2e-3, 0.9, 0.999, 1e-8};
  uint64_t seed = 0;  ///< the minibatch sampling stream
};

class RemapLearner {
 public:
  /// Builds the optimiser over `remap`'s parameters: move the network to its device first.
  RemapLearner(nets::ActionRemap remap, RemapLearnerOptions options);

  /// Appends one row: a model-coordinate state (any shape with the network's observation size;
  /// any device), its latent label, the action that was taken, and the row's weight in the loss
  /// (positive; see IlpoOptions::remap_importance_weights).
  void add(const torch::Tensor& model_state, int64_t latent, int64_t action, double weight = 1.0);

  /// One Adam step on the cross-entropy of π_ξ(a | z, s) over `batch_size` rows drawn uniformly
  /// without replacement from the buffer, averaged with the rows' weights. Returns the batch
  /// loss, or nothing (no step) while the buffer holds fewer rows than a batch.
  std::optional<double> update();

  int64_t size() const { return static_cast<int64_t>(latents_.size()); }
  int64_t updates() const { return updates_; }
  /// The buffer as tensors on the CPU (copies): states N x ..., latents N, actions N.
  torch::Tensor states() const;
  torch::Tensor latents() const;
  torch::Tensor actions() const;
  nets::ActionRemap remap() const { return remap_; }

 private:
  nets::ActionRemap remap_;
  RemapLearnerOptions options_;
  std::unique_ptr<common::FlatAdam> optimizer_;
  envs::Rng rng_;
  int64_t row_size_ = 0;
  std::vector<int64_t> state_shape_;
  std::vector<float> states_, weights_;
  std::vector<int64_t> latents_, actions_, order_, batch_rows_;
  int64_t updates_ = 0;
  bool weighted_ = false;  ///< some row's weight is not 1
};

}  // namespace ilpo::methods

#pragma once
/// ILPO step 1 (offline): trains E_p, G and π on demonstration transitions (s, s') with
///   L_min = mean_b min_z ||Δ - G(E_p(s), z)||²                     (G and E_p)
///   L_exp = mean_b ||Δ - Σ_z π(z|s) · stopgrad(G(E_p(s), z))||²   (π and E_p)
/// where Δ = s' - s, all in the model's coordinates (standardised when normalising).

#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "ilpo/common/adam_config.h"
#include "ilpo/common/flat_adam.h"
#include "ilpo/data/image_batch_stream.h"
#include "ilpo/data/transitions.h"
#include "ilpo/methods/ilpo/mlp_step1_kernel.h"
#include "ilpo/methods/ilpo/step1_summary.h"
#include "ilpo/nets/latent_model.h"

namespace ilpo::methods {

struct Step1Options {
  int epochs = 5;
  int64_t batch_size = 32;
  common::AdamConfig adam{2e-4, 0.5, 0.999, 1e-8};
  /// Fit the model's standardisers to the training states and deltas before training.
  bool normalize = false;
  uint64_t seed = 0;               ///< the shuffling stream
  int64_t eval_batch_size = 4096;  ///< rows per forward pass when evaluating (memory, not results)
  /// Train MLP models on the CPU with MlpStep1Kernel's hand-written pass instead of autograd:
  /// the same losses and gradients (to float rounding), 2-2.7x faster per step at the paper's
  /// vector sizes. Models it does not support always use autograd.
  bool fused_mlp_kernel = true;
  /// Conv models: step1_losses_winners_only, G's backward over each row's winning latent only
  /// (the same gradients; `ilpo bench train --only conv` measures the difference). Off: the
  /// fused loss node over all B x |Z| latents, as MLP models on the autograd path always use.
  bool winners_only_backward = true;
};

/// The two losses of one batch (scalar tensors, attached to the graph).
struct Step1Losses {
  torch::Tensor l_min;
  torch::Tensor l_exp;
};

/// L_min and L_exp for model-coordinate states B x ... and deltas B x ....
Step1Losses step1_losses(nets::LatentModelImpl& model, const torch::Tensor& model_states,
                         const torch::Tensor& model_deltas);
/// Same as step1_losses but from an existing forward pass's output.
Step1Losses step1_losses(const nets::LatentModelOutput& out, const torch::Tensor& model_deltas);

/// The same losses, and the same gradients, with G's backward run over each row's winning latent
/// alone. L_min's gradient reaches G only at argmin_z and L_exp's stops at G, so G for all
/// B x Z latents is needed as values only: they are computed without a graph, and the B winners
/// again with one. For the conv generator, whose B x Z decode is most of a step, that replaces
/// a forward and backward over B x Z images by a forward over B x Z and both over B.
Step1Losses step1_losses_winners_only(nets::LatentModelImpl& model,
                                      const torch::Tensor& model_states,
                                      const torch::Tensor& model_deltas);

/// L_min and L_exp over all rows (means over rows), without gradients, `chunk` rows per forward
/// pass. On held-out transitions L_exp says how well the latent policy predicts what the
/// demonstrator did next: a policy collapsed onto one latent predicts that latent's outcome
/// everywhere, which L_min cannot see (it ignores the policy).
Step1LossValues evaluate_step1_losses(nets::LatentModelImpl& model,
                                      const torch::Tensor& model_states,
                                      const torch::Tensor& model_deltas, int64_t chunk = 4096);
/// evaluate_step1_losses(...).l_min.
double evaluate_l_min(nets::LatentModelImpl& model, const torch::Tensor& model_states,
                      const torch::Tensor& model_deltas, int64_t chunk = 4096);

/// Model-coordinate (states, deltas) of raw transitions, on the model's device.
struct ModelBatch {
  torch::Tensor states;
  torch::Tensor deltas;
};
ModelBatch to_model_coordinates(nets::LatentModelImpl& model, const data::Transitions& raw);

/// Owns the optimiser of one model: build the trainer after the model is on its device and has
/// its weights (see common::FlatAdam).
class Step1Trainer {
 public:
  Step1Trainer(nets::LatentModel model, Step1Options options);

  /// Fits the standardisers (when normalising), then trains options.epochs epochs, reshuffling
  /// every epoch and dropping the last partial batch. `validation` may be empty. Throws
  /// ilpo::InputError when `train` has fewer rows than one batch.
  Step1Summary fit(const data::Transitions& train, const data::Transitions& validation,
                   const Step1EpochCallback& on_epoch = {});

  /// The same training on image minibatches streamed from a dataset file: one epoch per epoch of
  /// `stream` (which must have been made with options.epochs epochs and batch_size; the stream
  /// shuffles, drops the partial batch and decodes). `validation` may be empty (a bounded
  /// in-memory subset). Throws ilpo::InputError when normalising or the stream holds fewer rows
  /// than one batch.
  Step1Summary fit(data::ImageBatchStream& stream, const data::Transitions& validation,
                   const Step1EpochCallback& on_epoch = {});

  /// One gradient step of L_min + L_exp on a model-coordinate batch; returns its losses, detached.
  Step1Losses step(const torch::Tensor& model_states, const torch::Tensor& model_deltas);

  const std::vector<Step1EpochStats>& history() const { return history_; }
  nets::LatentModel model() const { return model_; }

 private:
  void finish_epoch(int epoch, const std::vector<torch::Tensor>& batch_min,
                    const std::vector<torch::Tensor>& batch_exp, const ModelBatch& val,
                    std::chrono::steady_clock::time_point start,
                    const Step1EpochCallback& on_epoch);
  Step1Summary finish(const ModelBatch& val);

  nets::LatentModel model_;
  Step1Options options_;
  std::unique_ptr<common::FlatAdam> optimizer_;
  std::unique_ptr<MlpStep1Kernel> kernel_;  ///< bound to the current batch size; see step()
  bool kernel_supported_ = false;
  std::vector<Step1EpochStats> history_;
  int64_t steps_ = 0;
};

}  // namespace ilpo::methods

#pragma once
/// Minibatch cross-entropy training of a network that maps rows of one or more input tensors to
/// class logits: BC's policy on demonstrated actions, and BCO's inverse model and policy. One
/// place for the shuffling (the project's portable RNG, so runs repeat exactly), the optimiser,
/// the divergence check, and the choice between autograd and the hand-written pass
/// (DenseClassifierKernel) that MLP networks train with on the CPU.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <torch/types.h>

#include "envs/random.h"
#include "ilpo/common/adam_config.h"
#include "ilpo/common/flat_adam.h"
#include "ilpo/nets/dense_layout.h"

namespace ilpo::methods {

/// The network under training: row-aligned inputs (each N x ...) -> logits N x classes.
using LogitsFunction = std::function<torch::Tensor(const std::vector<torch::Tensor>& inputs)>;

/// What the trainer trains.
struct ClassifierNetwork {
  std::vector<torch::Tensor> parameters;  ///< already on their device (FlatAdam's rule)
  LogitsFunction logits;
  /// The same network as dense layers (its modules' own tensors), or empty: with it, CPU float32
  /// training and prediction run the hand-written pass instead of autograd.
  nets::MaybeDenseLayout dense;
};

struct ClassifierTrainerOptions {
  int64_t batch_size = 32;  ///< rows per step (all rows when there are fewer)
  common::AdamConfig adam;
  uint64_t seed = 0;  ///< the shuffling stream
  /// Train and predict with DenseClassifierKernel where the network's layout allows (same
  /// losses and gradients up to float rounding); false: always autograd (tests, benchmarks).
  bool hand_written_pass = true;
};

class DenseClassifierKernel;

class ClassifierTrainer {
 public:
  ClassifierTrainer(ClassifierNetwork network, ClassifierTrainerOptions options);
  ~ClassifierTrainer();

  /// `updates` Adam steps on the mean cross-entropy of minibatches of (inputs, labels) rows,
  /// taken in order from shuffled passes over the rows (a fresh permutation per pass, the
  /// remainder of a pass dropped). Returns the mean loss over the steps (NaN for 0 updates);
  /// throws DivergenceError naming `what` when it is not finite.
  double train(const std::vector<torch::Tensor>& inputs, const torch::Tensor& labels,
               int64_t updates, const std::string& what);

  /// argmax of the network's logits for every row of `inputs` (int64, N, on their device).
  torch::Tensor predict(const std::vector<torch::Tensor>& inputs);

  /// Steps taken per full pass over `rows` rows.
  int64_t updates_per_pass(int64_t rows) const;
  int64_t steps() const { return optimizer_->steps(); }
  /// Whether train and predict run the hand-written pass (for CPU float32 inputs).
  bool uses_hand_written_pass() const { return kernel_ != nullptr; }

 private:
  // The kernel's pointers to each input's rows, or empty when an input is not CPU float32
  // contiguous N x D (then autograd runs).
  std::vector<const float*> kernel_inputs(const std::vector<torch::Tensor>& inputs) const;

  LogitsFunction logits_;
  ClassifierTrainerOptions options_;
  std::unique_ptr<common::FlatAdam> optimizer_;
  std::unique_ptr<DenseClassifierKernel> kernel_;
  envs::Rng rng_;
};

/// argmax of the logits for every row, computed without gradients in chunks of `chunk` rows
/// (int64, N, on the inputs' device).
torch::Tensor predicted_classes(const LogitsFunction& logits,
                                const std::vector<torch::Tensor>& inputs, int64_t chunk = 8192);

/// Fraction of rows where `predicted` equals `labels` (NaN when there are none).
double agreement(const torch::Tensor& predicted, const torch::Tensor& labels);

}  // namespace ilpo::methods

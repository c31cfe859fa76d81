#pragma once
/// K independent copies of ILPO's step-1 MLP network (E_p, G, π) evaluated as one: every
/// parameter of the K LatentModels is stacked along a leading K axis and each layer becomes one
/// batched matrix product (baddbmm) over the K copies. The arithmetic per copy is the single
/// model's; what the stacking saves is the fixed cost of every operator, autograd node and
/// optimiser pass, paid once for K seeds instead of K times (most of a step at CartPole sizes).
///
/// The copies share nothing: each copy's outputs depend only on its own slice of the parameters,
/// so the gradient of a sum of per-copy losses is, slice by slice, each copy's own gradient.

#include <cstdint>
#include <string>
#include <vector>

#include <torch/types.h>

#include "ilpo/nets/latent_model.h"

namespace ilpo::ensemble {

/// What one batched forward pass computes, in model coordinates.
struct StackedOutput {
  torch::Tensor deltas;  ///< G(E_p(s), z): K x B x Z x D
  torch::Tensor logits;  ///< π's logits: K x B x Z
};

class StackedLatentModel {
 public:
  /// Copies the parameters of `models` (all MLP, same options, same device; at least one) into
  /// stacked leaf tensors that require gradients. The models themselves are left untouched.
  /// Throws ilpo::InputError for an empty list, a conv model, or models of different shapes.
  explicit StackedLatentModel(const std::vector<nets::LatentModel>& models);

  /// Model-coordinate states K x B x D (copy k's batch in row k) -> outputs for every copy.
  StackedOutput forward(const torch::Tensor& model_states) const;
  /// E_p(s) only: K x B x D -> K x B x embedding.
  torch::Tensor embed(const torch::Tensor& model_states) const;

  /// Writes copy k's slice of every stacked parameter into `model` (same options as the copies).
  void copy_to(int64_t k, nets::LatentModelImpl& model) const;

  /// The stacked leaf tensors, in the models' named_parameters() order (for the optimiser).
  std::vector<torch::Tensor> parameters() const { return parameters_; }
  int64_t copies() const { return copies_; }
  const nets::LatentModelOptions& options() const { return options_; }

 private:
  const torch::Tensor& get(const char* name) const;

  nets::LatentModelOptions options_;
  int64_t copies_ = 0;
  std::vector<std::string> names_;
  std::vector<torch::Tensor> parameters_;
};

}  // namespace ilpo::ensemble

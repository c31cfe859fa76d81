#pragma once
/// ILPO's step-1 losses for K stacked copies at once, one value per copy:
///   L_min[k] = mean_b min_z ||Δ[k,b] - G[k,b,z]||²
///   L_exp[k] = mean_b ||Δ[k,b] - Σ_z π[k,b,z] · stopgrad(G[k,b,z])||²
/// the same functions (and the same hand-written gradients) as methods::step1_losses, with a
/// leading copy axis.

#include <torch/types.h>

namespace ilpo::ensemble {

struct StackedStep1Losses {
  torch::Tensor l_min;  ///< K, attached to the graph
  torch::Tensor l_exp;  ///< K, attached to the graph
};

/// `deltas` K x B x Z x F (G's output, flattened per latent), `logits` K x B x Z, `target`
/// K x B x F (the observed Δ in model coordinates).
StackedStep1Losses stacked_step1_losses(const torch::Tensor& deltas, const torch::Tensor& logits,
                                        const torch::Tensor& target);

}  // namespace ilpo::ensemble

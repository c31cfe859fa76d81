#pragma once
/// ILPO's step-1 network: the embedding E_p, the generator G and the latent policy π, plus the
/// standardisation of states and deltas the model was trained with (identity when training did
/// not normalize). Everything it holds moves with `.to(device)` and is saved with the module.
///
/// Two coordinate systems: *raw* (as the environment reports states) and *model* (states and
/// deltas after the standardisers). `forward` works in model coordinates; `to_model_states` and
/// `to_model_deltas` convert.

#include <cstdint>
#include <string>
#include <vector>

#include <torch/nn/module.h>
#include <torch/nn/pimpl.h>

#include "ilpo/nets/encoder.h"
#include "ilpo/nets/generator.h"
#include "ilpo/nets/latent_policy_head.h"
#include "ilpo/nets/net_kind.h"
#include "ilpo/nets/standardizer.h"

namespace ilpo::nets {

struct LatentModelOptions {
  NetKind kind = NetKind::Mlp;
  std::vector<int64_t> observation_shape;  ///< {D} for vectors, {C, H, W} for images
  int64_t latents = 2;                     ///< |Z|
  int64_t encoder_hidden = 128;    ///< mlp E_p: FC(encoder_hidden) -> lrelu -> FC(embedding)
  int64_t embedding = 256;         ///< mlp only; conv E_p uses the paper's stack for the image
  int64_t latent_embedding = 256;  ///< G: one-hot z -> FC(latent_embedding) (paper, images: 120)
  int64_t decoder_hidden = 128;    ///< mlp G: FC(decoder_hidden) -> lrelu -> FC(D)
  double leak = 0.2;
  bool split_first_layer = true;    ///< see GeneratorOptions::split_first_layer
  bool state_action_layer = false;  ///< mlp G: see GeneratorOptions::state_action_layer
  /// Conv: U-Net skip connections from E_p's levels into G (GeneratorOptions::skip_connections).
  /// Without them the plain bottleneck stack of the appendix often stays at the mean-Δ plateau.
  bool skip_connections = true;

  EncoderOptions encoder_options() const;
  GeneratorOptions generator_options() const;
  LatentPolicyHeadOptions policy_options() const;
  int64_t observation_size() const;  ///< product of observation_shape
};

/// What one forward pass computes, in model coordinates.
struct LatentModelOutput {
  torch::Tensor embedding;  ///< E_p(s): B x embedding
  torch::Tensor deltas;     ///< G(E_p(s), z) for every z: B x Z x observation_shape
  torch::Tensor logits;     ///< π's logits: B x Z
};

class LatentModelImpl : public torch::nn::Module {
 public:
  explicit LatentModelImpl(const LatentModelOptions& options);

  /// E_p, G for all latents and π's logits for model-coordinate states (B x observation_shape).
  LatentModelOutput forward(const torch::Tensor& model_states);
  /// π's logits only (skips the generator).
  torch::Tensor policy_logits(const torch::Tensor& model_states);
  /// G(E_p(s), z) for every z only: B x Z x observation_shape.
  torch::Tensor predict_deltas(const torch::Tensor& model_states);

  torch::Tensor to_model_states(const torch::Tensor& raw_states) { return state_norm(raw_states); }
  torch::Tensor to_model_deltas(const torch::Tensor& raw_deltas) { return delta_norm(raw_deltas); }
  /// Raw next states s + Δ for model-coordinate deltas (B x Z x ...) of raw states (B x ...).
  torch::Tensor predicted_next_states(const torch::Tensor& raw_states,
                                      const torch::Tensor& model_deltas);

  /// Sets both standardisers from raw states and raw deltas (N x ...).
  void fit_normalization(const torch::Tensor& raw_states, const torch::Tensor& raw_deltas);
  /// Whether the standardisers are anything but the identity.
  bool normalizes() const;

  const LatentModelOptions& options() const { return options_; }
  int64_t num_latents() const { return options_.latents; }

  Encoder encoder{nullptr};
  Generator generator{nullptr};
  LatentPolicyHead policy{nullptr};
  Standardizer state_norm{nullptr};
  Standardizer delta_norm{nullptr};

 private:
  LatentModelOptions options_;
};
TORCH_MODULE(LatentModel);

/// The MLP latent model's parameters, by the names its modules register, in named_parameters()
/// order: what code that lays the parameters out itself (the seed ensemble's stacking, the
/// hand-written step-1 pass) relies on.
const std::vector<std::string>& mlp_parameter_names();

}  // namespace ilpo::nets

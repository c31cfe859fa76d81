#pragma once
/// The fully connected generator of the paper's appendix: one-hot z -> FC(latent_embedding),
/// concatenated with E(s), lrelu, FC(hidden) -> lrelu -> FC(D). All |Z| latents in one pass.
/// With state_action_layer (the authors' code) the FC after the concatenation is a linear
/// FC(embedding), then lrelu -> FC(hidden) -> lrelu -> FC(D).

#include <functional>

#include <torch/nn/modules/linear.h>

#include "ilpo/nets/generator.h"

namespace ilpo::nets {

/// Reads embedding, latents, latent_embedding, hidden, output_shape (must be {D}), leak,
/// split_first_layer and state_action_layer.
class MlpGeneratorImpl : public GeneratorImpl {
 public:
  explicit MlpGeneratorImpl(const GeneratorOptions& options);
  /// B x embedding -> B x Z x D.
  torch::Tensor forward(const torch::Tensor& embedding,
                        const std::vector<torch::Tensor>& skips = {}) override;
  /// B x K chosen latents -> B x K x D (always in the split form; the same function).
  torch::Tensor decode(const torch::Tensor& embedding, const torch::Tensor& latents,
                       const std::vector<torch::Tensor>& skips = {}) override;
  int64_t num_latents() const override { return options_.latents; }
  /// Draws a layer's weight and bias (undefined when it has none) knowing the layer's fans.
  using LayerDraw = std::function<void(torch::Tensor& weight, torch::Tensor& bias, int64_t fan_in,
                                       int64_t fan_out)>;
  /// Draws the first layer's two blocks as the one layer they are: fan-in embedding +
  /// latent_embedding for both (the constructor does this with LibTorch's default bound).
  void draw_first_layer(const LayerDraw& draw);
  const GeneratorOptions& options() const { return options_; }

 private:
  GeneratorOptions options_;
  torch::nn::Linear fc_latent{nullptr};  ///< one-hot z (Z) -> latent_embedding
  /// The decoder's first layer FC([E(s), latent embedding]) -> hidden (with state_action_layer:
  /// -> embedding), stored as its two column blocks: the part acting on E(s) (with the bias)
  /// and the part acting on the latent.
  torch::nn::Linear fc_hidden_state{nullptr};
  torch::nn::Linear fc_hidden_latent{nullptr};
  torch::nn::Linear fc_state_action_out{nullptr};  ///< state_action_layer: embedding -> hidden
  torch::nn::Linear fc_out{nullptr};               ///< hidden -> D

  /// The first layer's output for E(s)'s part (B x W) and the latents' part (Z x W), and the
  /// step from their sum to the layer before fc_out.
  torch::Tensor latent_features() const;
  torch::Tensor after_first_layer(const torch::Tensor& first);
};
TORCH_MODULE(MlpGenerator);

}  // namespace ilpo::nets

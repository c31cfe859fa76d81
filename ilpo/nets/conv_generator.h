#pragma once
/// The deconvolutional generator of the paper's appendix: one-hot z -> FC(latent_embedding),
/// tiled over the embedding's h x w and joined with E(s) channel-wise, lrelu, then 4x4 stride-2
/// transposed convolutions back to the image (128 x 128: Deconv120 -> 120 -> 120 -> 60 -> 30 ->
/// C), all |Z| latents in one pass.
///
/// With skip connections (GeneratorOptions::skip_connections) it is a U-Net: deconvolution i > 0
/// reads [x, e] where e is the encoder's map of x's resolution. That deconvolution is stored as
/// two (one on x with the bias, one on e), because e is the same for every latent: its part is
/// computed once per state and broadcast over Z instead of being tiled Z times. Same function as
/// the concatenation. The first deconvolution likewise (GeneratorOptions::split_first_layer):
/// its input [E(s), latent] is linear in each part, so the state's part is deconvolved once per
/// row and each latent's tiled map once per latent; before, the B x Z concatenation ran the
/// slowest level of a step (LibTorch's CPU transposed convolution manages 15 GFLOP/s on its 2x2
/// input).
///
/// The output is linear (no tanh): Δ of images scaled to [0, 1] lies in [-1, 1] and is often
/// exactly ±1 where flat-coloured sprites move, which a tanh reaches only at infinity.

#include <vector>

#include <torch/nn/modules/conv.h>
#include <torch/nn/modules/linear.h>

#include "ilpo/nets/conv_layout.h"
#include "ilpo/nets/generator.h"

namespace ilpo::nets {

/// Reads embedding (must equal the layout's embedding size), latents, latent_embedding,
/// output_shape (must be {C, H, W}), conv_channels, skip_connections, split_first_layer and
/// leak.
class ConvGeneratorImpl : public GeneratorImpl {
 public:
  explicit ConvGeneratorImpl(const GeneratorOptions& options);
  /// B x embedding -> B x Z x C x H x W. With skip connections `skips` must be the encoder's
  /// levels (ilpo::InputError otherwise); without, it is ignored.
  torch::Tensor forward(const torch::Tensor& embedding,
                        const std::vector<torch::Tensor>& skips = {}) override;
  torch::Tensor decode(const torch::Tensor& embedding, const torch::Tensor& latents,
                       const std::vector<torch::Tensor>& skips = {}) override;
  int64_t num_latents() const override { return options_.latents; }
  const ConvLayout& layout() const { return layout_; }

 private:
  /// Deconvolution 0 of lrelu(E(s)) (B x c x h x w) joined with table's rows (Z x l, the
  /// latents' lrelu(FC(one-hot))) picked by `latents` (B x K): B*K x out x 2h x 2w.
  torch::Tensor first_level(const torch::Tensor& state, const torch::Tensor& table,
                            const torch::Tensor& latents);

  GeneratorOptions options_;
  ConvLayout layout_;
  torch::nn::Linear fc_latent{nullptr};  ///< one-hot z (Z) -> latent_embedding
  std::vector<torch::nn::ConvTranspose2d> deconvs_;
  /// Skip connections: skip_deconvs_[i - 1] is deconvolution i's part on the encoder's map.
  std::vector<torch::nn::ConvTranspose2d> skip_deconvs_;
};
TORCH_MODULE(ConvGenerator);

}  // namespace ilpo::nets

#pragma once
/// The generator G(E(s), z) of step 1, behind an interface that the MLP and the
/// deconvolutional variants implement. It predicts the change Δ = s' - s for every latent action
/// at once.

#include <cstdint>
#include <vector>

#include <torch/nn/module.h>
#include <torch/nn/pimpl.h>

#include "ilpo/nets/net_kind.h"

namespace ilpo::nets {

/// Options shared by every generator variant; each variant documents which fields it reads.
struct GeneratorOptions {
  NetKind kind = NetKind::Mlp;
  int64_t embedding = 256;            ///< size of the state embedding E(s) it reads
  int64_t latents = 2;                ///< |Z|
  int64_t latent_embedding = 256;     ///< width of the one-hot latent's FC layer
  int64_t hidden = 128;               ///< MLP: width of the decoder's hidden layer
  std::vector<int64_t> output_shape;  ///< shape of one Δ: {D} for vectors, {C, H, W} for images
  double leak = 0.2;
  /// Conv: the encoder's conv_channels (empty: the default stack), from which the generator
  /// takes the embedding's C x h x w shape and mirrors its widths back up.
  std::vector<int64_t> conv_channels;
  /// Compute the first decoder layer as W_e·lrelu(E) + W_z·lrelu(latent) broadcast over B x Z
  /// instead of materialising the B x Z x (E + latent) concatenation (MLP: FC; conv: the first
  /// deconvolution). Same parameters and the same function; only the speed (and float rounding)
  /// differs.
  bool split_first_layer = true;
  /// MLP: the authors' code's generator (ashedwards/ILPO): the first layer over [lrelu(E(s)),
  /// latent embedding] is a linear FC back to the embedding's width, followed by lrelu and
  /// FC(hidden), so G has one more layer than the appendix lists. Off: the appendix's
  /// FC(hidden) directly after the concatenation. Models with it train through autograd (the
  /// hand-written step-1 pass and the ensemble know only the appendix's layers).
  bool state_action_layer = false;
  /// Conv: U-Net skip connections. Each deconvolution above the first also reads the encoder's
  /// map of the same resolution, so the generator need not rebuild the whole scene from the
  /// bottleneck: Δ of a scrolling camera is mostly a local shift of what is already in s.
  bool skip_connections = false;
};

/// G: embeddings B x embedding -> predicted deltas B x Z x output_shape, latent z in row z.
/// `skips` are the encoder's EncoderFeatures::levels, read by generators with skip connections
/// (and ignored by the others).
class GeneratorImpl : public torch::nn::Module {
 public:
  virtual torch::Tensor forward(const torch::Tensor& embedding,
                                const std::vector<torch::Tensor>& skips = {}) = 0;
  /// G for chosen latents only: `latents` is int64 B x K, row b's own K latents, and the result
  /// B x K x output_shape holds G(E(s_b), latents[b][k]), the same values forward() gives for
  /// them. Step 1 uses it to run G's backward over each row's winning latent alone.
  virtual torch::Tensor decode(const torch::Tensor& embedding, const torch::Tensor& latents,
                               const std::vector<torch::Tensor>& skips = {}) = 0;
  virtual int64_t num_latents() const = 0;
};
TORCH_MODULE(Generator);

/// Throws std::invalid_argument unless `latents` is int64 B x K for an embedding of B rows.
void check_decode_latents(const torch::Tensor& embedding, const torch::Tensor& latents);

/// The generator variant `options.kind` selects. Throws ilpo::InputError for an output shape the
/// variant cannot produce.
Generator make_generator(const GeneratorOptions& options);

}  // namespace ilpo::nets

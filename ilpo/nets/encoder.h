#pragma once
/// The state embedding E(s) (E_p in step 1, E_a in step 2's action remapping), behind an
/// interface that the MLP and the convolutional variants implement.

#include <cstdint>
#include <vector>

#include <torch/nn/module.h>
#include <torch/nn/pimpl.h>

#include "ilpo/nets/dense_layout.h"
#include "ilpo/nets/net_kind.h"

namespace ilpo::nets {

/// Options shared by every encoder variant; each variant documents which fields it reads.
struct EncoderOptions {
  NetKind kind = NetKind::Mlp;
  std::vector<int64_t> input_shape;  ///< {D} for vectors, {C, H, W} for images
  int64_t hidden = 128;              ///< MLP: width of the first layer
  int64_t embedding = 256;           ///< MLP: size of the embedding (the last layer, no activation)
  double leak = 0.2;                 ///< negative slope of the leaky ReLUs
  /// Conv: output channels of each 4x4 stride-2 level; the embedding is the last level's output,
  /// flattened (no activation). Empty: the paper's stack for the resolution (see
  /// default_conv_channels), e.g. BCO's smaller image embedding is {15, 30}.
  std::vector<int64_t> conv_channels;
};

/// The options every user of an encoder builds the same way (E_p, E_a, BC's embedding).
EncoderOptions make_encoder_options(NetKind kind, std::vector<int64_t> input_shape, int64_t hidden,
                                    int64_t embedding, double leak);

/// E(s) together with the intermediate maps a U-Net generator joins back in.
struct EncoderFeatures {
  torch::Tensor embedding;  ///< B x embedding_size(), what forward returns
  /// Conv: every level's map but the last, after its leaky ReLU (what the next level reads),
  /// finest first (level 0 is H/2 x W/2). MLP: none.
  std::vector<torch::Tensor> levels;
};

/// E(s): observations B x input_shape -> embeddings B x embedding_size(). The output is the raw
/// last layer; users apply the leaky ReLU themselves, as the paper's heads do. Users size their
/// heads from embedding_size(), which for conv encoders follows from the image and the channels.
class EncoderImpl : public torch::nn::Module {
 public:
  virtual torch::Tensor forward(const torch::Tensor& observations) = 0;
  /// forward plus the intermediate maps; the default (MLP) has none.
  virtual EncoderFeatures forward_features(const torch::Tensor& observations) {
    return {forward(observations), {}};
  }
  virtual int64_t embedding_size() const = 0;
  /// The encoder as fully connected layers (the last without activation, like forward), for a
  /// hand-written pass; empty when it is not made of them (conv).
  virtual std::vector<DenseLayer> dense_layers() const { return {}; }
};
TORCH_MODULE(Encoder);

/// The encoder variant `options.kind` selects. Throws ilpo::InputError for an input shape the
/// variant cannot read ({D} for mlp, {C, H, W} for conv).
Encoder make_encoder(const EncoderOptions& options);

}  // namespace ilpo::nets

#pragma once
/// BCO's two networks, each on its own copy of ILPO's state embedding E_p (any encoder variant),
/// with states standardised first (identity until fitted):
///  - inverse dynamics f(a | s, s'): concat(E_p(s), E_p(s')) -> lrelu -> FC(|A|), one E_p
///    applied to both states;
///  - policy π(a | s): E_p(s) -> lrelu -> FC(64) -> lrelu -> FC(32) -> FC(|A|), the same head as
///    ILPO's action remapping. The lrelu on E_p's raw output is the one every head in this
///    project applies (encoders end in a plain linear layer).
/// Both return logits.

#include <cstdint>
#include <vector>

#include <torch/nn/module.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/pimpl.h>

#include "ilpo/nets/dense_layout.h"
#include "ilpo/nets/encoder.h"
#include "ilpo/nets/standardizer.h"

namespace ilpo::methods {

struct BcoNetworkOptions {
  nets::NetKind kind = nets::NetKind::Mlp;
  std::vector<int64_t> observation_shape;  ///< {D} for vectors, {C, H, W} for images
  int64_t num_actions = 2;
  int64_t encoder_hidden = 128;  ///< E_p: FC(encoder_hidden) -> lrelu -> FC(embedding)
  int64_t embedding = 256;
  int64_t hidden1 = 64;  ///< policy head
  int64_t hidden2 = 32;
  double leak = 0.2;
  std::vector<int64_t> conv_channels;  ///< conv: see nets::EncoderOptions::conv_channels

  nets::EncoderOptions encoder_options() const;
  nets::StandardizerOptions standardizer_options() const;
};

class InverseDynamicsImpl : public torch::nn::Module {
 public:
  /// Throws ilpo::InputError for no actions or a shape the encoder cannot read.
  explicit InverseDynamicsImpl(const BcoNetworkOptions& options);
  /// Raw states and next states (B x observation_shape each) -> logits B x |A|.
  torch::Tensor forward(const torch::Tensor& raw_states, const torch::Tensor& raw_next_states);
  const BcoNetworkOptions& options() const { return options_; }
  /// The network as dense layers for the hand-written pass; empty for conv encoders.
  nets::MaybeDenseLayout dense_layout() const;

  nets::Standardizer state_norm{nullptr};
  nets::Encoder encoder{nullptr};

 private:
  BcoNetworkOptions options_;
  torch::nn::Linear fc_out{nullptr};
};
TORCH_MODULE(InverseDynamics);

class BcoPolicyImpl : public torch::nn::Module {
 public:
  explicit BcoPolicyImpl(const BcoNetworkOptions& options);
  /// Raw states B x observation_shape -> logits B x |A|.
  torch::Tensor forward(const torch::Tensor& raw_states);
  const BcoNetworkOptions& options() const { return options_; }
  /// The network as dense layers for the hand-written pass; empty for conv encoders.
  nets::MaybeDenseLayout dense_layout() const;

  nets::Standardizer state_norm{nullptr};
  nets::Encoder encoder{nullptr};

 private:
  BcoNetworkOptions options_;
  torch::nn::Linear fc1{nullptr}, fc2{nullptr}, fc_out{nullptr};
};
TORCH_MODULE(BcoPolicy);

}  // namespace ilpo::methods

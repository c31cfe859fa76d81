#pragma once
/// Behavioural cloning's policy π(a | s), the paper's BC baseline head on ILPO's state embedding:
/// standardise(s) -> E_p (any encoder variant) -> lrelu -> FC(|A|). Returns logits.

#include <cstdint>
#include <vector>

#include <torch/nn/module.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/pimpl.h>

#include "ilpo/nets/dense_layout.h"
#include "ilpo/nets/encoder.h"
#include "ilpo/nets/standardizer.h"

namespace ilpo::methods {

struct BcPolicyOptions {
  nets::NetKind kind = nets::NetKind::Mlp;
  std::vector<int64_t> observation_shape;  ///< {D} for vectors, {C, H, W} for images
  int64_t num_actions = 2;
  int64_t encoder_hidden = 128;  ///< E_p: FC(encoder_hidden) -> lrelu -> FC(embedding)
  int64_t embedding = 256;
  double leak = 0.2;
};

class BcPolicyImpl : public torch::nn::Module {
 public:
  /// Throws ilpo::InputError for no actions or a shape the encoder cannot read.
  explicit BcPolicyImpl(const BcPolicyOptions& options);
  /// Raw observations B x observation_shape -> logits B x |A|.
  torch::Tensor forward(const torch::Tensor& raw_states);
  const BcPolicyOptions& options() const { return options_; }
  /// The network as dense layers for the hand-written pass; empty for conv encoders.
  nets::MaybeDenseLayout dense_layout() const;

  nets::Standardizer state_norm{nullptr};  ///< identity until fitted
  nets::Encoder encoder{nullptr};          ///< E_p

 private:
  BcPolicyOptions options_;
  torch::nn::Linear fc_out{nullptr};
};
TORCH_MODULE(BcPolicy);

/// The element count of one observation of `shape` (what a Standardizer over it needs).
int64_t observation_size(const std::vector<int64_t>& shape);

}  // namespace ilpo::methods

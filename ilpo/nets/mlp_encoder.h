#pragma once
/// The fully connected state embedding of the paper's appendix: FC(hidden) -> lrelu ->
/// FC(embedding).

#include <torch/nn/modules/linear.h>

#include "ilpo/nets/encoder.h"

namespace ilpo::nets {

/// Reads input_shape (must be {D}), hidden, embedding and leak.
class MlpEncoderImpl : public EncoderImpl {
 public:
  explicit MlpEncoderImpl(const EncoderOptions& options);
  torch::Tensor forward(const torch::Tensor& observations) override;
  int64_t embedding_size() const override { return options_.embedding; }
  std::vector<DenseLayer> dense_layers() const override;
  const EncoderOptions& options() const { return options_; }

 private:
  EncoderOptions options_;
  torch::nn::Linear fc1{nullptr}, fc2{nullptr};
};
TORCH_MODULE(MlpEncoder);

}  // namespace ilpo::nets

#include "ilpo/nets/mlp_encoder.h"

#include <torch/torch.h>

namespace ilpo::nets {

MlpEncoderImpl::MlpEncoderImpl(const EncoderOptions& options) : options_(options) {
  if (options.input_shape.size() != 1 || options.input_shape[0] < 1)
    throw InputError("mlp encoder: input_shape must be {D} with D >= 1");
  fc1 = register_module("fc1", torch::nn::Linear(options.input_shape[0], options.hidden));
  fc2 = register_module("fc2", torch::nn::Linear(options.hidden, options.embedding));
}

torch::Tensor MlpEncoderImpl::forward(const torch::Tensor& observations) {
  return fc2(torch::leaky_relu(fc1(observations), options_.leak));
}

std::vector<DenseLayer> MlpEncoderImpl::dense_layers() const {
  return {{fc1->weight, fc1->bias, true}, {fc2->weight, fc2->bias, false}};
}

}  // namespace ilpo::nets

#include "ilpo/methods/bc/bc_policy.h"

#include <torch/torch.h>

#include "base/input_error.h"

namespace ilpo::methods {

int64_t observation_size(const std::vector<int64_t>& shape) {
  int64_t size = 1;
  for (const int64_t d : shape) size *= d;
  return size;
}

BcPolicyImpl::BcPolicyImpl(const BcPolicyOptions& options) : options_(options) {
  if (options.num_actions < 1) throw InputError("bc policy: num_actions must be at least 1");
  nets::StandardizerOptions norm;
  norm.size = observation_size(options.observation_shape);
  state_norm = register_module("state_norm", nets::Standardizer(norm));
  nets::EncoderOptions e;
  e.kind = options.kind;
  e.input_shape = options.observation_shape;
  e.hidden = options.encoder_hidden;
  e.embedding = options.embedding;
  e.leak = options.leak;
  encoder = register_module("encoder", nets::make_encoder(e));
  fc_out =
      register_module("fc_out", torch::nn::Linear(encoder->embedding_size(), options.num_actions));
}

nets::MaybeDenseLayout BcPolicyImpl::dense_layout() const {
  return nets::classifier_layout(*state_norm, *encoder, 1, {{fc_out->weight, fc_out->bias, false}},
                                 options_.leak);
}

torch::Tensor BcPolicyImpl::forward(const torch::Tensor& raw_states) {
  return fc_out(torch::leaky_relu(encoder->forward(state_norm(raw_states)), options_.leak));
}

}  // namespace ilpo::methods

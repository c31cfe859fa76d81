#include "ilpo/methods/bco/bco_networks.h"

#include <torch/torch.h>

#include "base/input_error.h"
#include "ilpo/methods/bc/bc_policy.h"

namespace ilpo::methods {

nets::EncoderOptions BcoNetworkOptions::encoder_options() const {
  nets::EncoderOptions e;
  e.kind = kind;
  e.input_shape = observation_shape;
  e.hidden = encoder_hidden;
  e.embedding = embedding;
  e.leak = leak;
  e.conv_channels = conv_channels;
  return e;
}

nets::StandardizerOptions BcoNetworkOptions::standardizer_options() const {
  nets::StandardizerOptions s;
  s.size = observation_size(observation_shape);
  return s;
}

InverseDynamicsImpl::InverseDynamicsImpl(const BcoNetworkOptions& options) : options_(options) {
  if (options.num_actions < 1) throw InputError("bco inverse model: num_actions must be >= 1");
  state_norm = register_module("state_norm", nets::Standardizer(options.standardizer_options()));
  encoder = register_module("encoder", nets::make_encoder(options.encoder_options()));
  fc_out = register_module("fc_out",
                           torch::nn::Linear(2 * encoder->embedding_size(), options.num_actions));
}

nets::MaybeDenseLayout InverseDynamicsImpl::dense_layout() const {
  return nets::classifier_layout(*state_norm, *encoder, 2, {{fc_out->weight, fc_out->bias, false}},
                                 options_.leak);
}

torch::Tensor InverseDynamicsImpl::forward(const torch::Tensor& raw_states,
                                           const torch::Tensor& raw_next_states) {
  // One encoder pass over both halves: half the kernel launches of two passes.
  const int64_t batch = raw_states.size(0);
  const torch::Tensor both =
      encoder->forward(state_norm(torch::cat({raw_states, raw_next_states}, 0)));
  const torch::Tensor joint =
      torch::cat({both.narrow(0, 0, batch), both.narrow(0, batch, batch)}, 1);
  return fc_out(torch::leaky_relu(joint, options_.leak));
}

BcoPolicyImpl::BcoPolicyImpl(const BcoNetworkOptions& options) : options_(options) {
  if (options.num_actions < 1) throw InputError("bco policy: num_actions must be >= 1");
  state_norm = register_module("state_norm", nets::Standardizer(options.standardizer_options()));
  encoder = register_module("encoder", nets::make_encoder(options.encoder_options()));
  fc1 = register_module("fc1", torch::nn::Linear(encoder->embedding_size(), options.hidden1));
  fc2 = register_module("fc2", torch::nn::Linear(options.hidden1, options.hidden2));
  fc_out = register_module("fc_out", torch::nn::Linear(options.hidden2, options.num_actions));
}

nets::MaybeDenseLayout BcoPolicyImpl::dense_layout() const {
  return nets::classifier_layout(*state_norm, *encoder, 1,
                                 {{fc1->weight, fc1->bias, true},
                                  {fc2->weight, fc2->bias, false},
                                  {fc_out->weight, fc_out->bias, false}},
                                 options_.leak);
}

torch::Tensor BcoPolicyImpl::forward(const torch::Tensor& raw_states) {
  const double leak = options_.leak;
  const torch::Tensor e = torch::leaky_relu(encoder->forward(state_norm(raw_states)), leak);
  return fc_out(fc2(torch::leaky_relu(fc1(e), leak)));
}

}  // namespace ilpo::methods

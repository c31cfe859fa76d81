#include "ilpo/methods/lapo/lapo_networks.h"

#include <torch/torch.h>

#include "base/input_error.h"

namespace ilpo::methods {
namespace {

nets::StandardizerOptions lapo_norm_options(int64_t size) {
  nets::StandardizerOptions s;
  s.size = size;
  return s;
}

void check_lapo_sizes(const LapoNetworkOptions& o) {
  if (o.state_dim < 1 || o.hidden < 1 || o.num_actions < 1)
    throw InputError("lapo networks: state_dim, hidden and num_actions must be >= 1");
}

}  // namespace

LapoInverseModelImpl::LapoInverseModelImpl(const LapoNetworkOptions& o) : leak_(o.leak) {
  check_lapo_sizes(o);
  state_norm = register_module("state_norm", nets::Standardizer(lapo_norm_options(o.state_dim)));
  fc1 = register_module("fc1", torch::nn::Linear(2 * o.state_dim, o.hidden));
  fc2 = register_module("fc2", torch::nn::Linear(o.hidden, o.hidden));
  fc_out = register_module("fc_out", torch::nn::Linear(o.hidden, o.latent_dim()));
  quantizer = register_module("quantizer", VectorQuantizer(o.quantizer));
}

InverseOutput LapoInverseModelImpl::forward(const torch::Tensor& raw_states,
                                            const torch::Tensor& raw_next_states) {
  const torch::Tensor x = torch::cat({state_norm(raw_states), state_norm(raw_next_states)}, 1);
  InverseOutput out;
  out.continuous = fc_out(torch::leaky_relu(fc2(torch::leaky_relu(fc1(x), leak_)), leak_));
  out.quantized = quantizer(out.continuous);
  return out;
}

LapoForwardModelImpl::LapoForwardModelImpl(const LapoNetworkOptions& o) : leak_(o.leak) {
  check_lapo_sizes(o);
  state_norm = register_module("state_norm", nets::Standardizer(lapo_norm_options(o.state_dim)));
  delta_norm = register_module("delta_norm", nets::Standardizer(lapo_norm_options(o.state_dim)));
  fc1 = register_module("fc1", torch::nn::Linear(o.state_dim + o.latent_dim(), o.hidden));
  fc2 = register_module("fc2", torch::nn::Linear(o.hidden, o.hidden));
  fc_out = register_module("fc_out", torch::nn::Linear(o.hidden, o.state_dim));
}

torch::Tensor LapoForwardModelImpl::forward(const torch::Tensor& raw_states,
                                            const torch::Tensor& latents) {
  const torch::Tensor x = torch::cat({state_norm(raw_states), latents}, 1);
  return fc_out(torch::leaky_relu(fc2(torch::leaky_relu(fc1(x), leak_)), leak_));
}

torch::Tensor LapoForwardModelImpl::target(const torch::Tensor& raw_states,
                                           const torch::Tensor& raw_next_states) {
  return delta_norm(raw_next_states - raw_states);
}

LapoLatentPolicyImpl::LapoLatentPolicyImpl(const LapoNetworkOptions& o) : leak_(o.leak) {
  check_lapo_sizes(o);
  state_norm = register_module("state_norm", nets::Standardizer(lapo_norm_options(o.state_dim)));
  fc1 = register_module("fc1", torch::nn::Linear(o.state_dim, o.hidden));
  fc2 = register_module("fc2", torch::nn::Linear(o.hidden, o.hidden));
  fc_out = register_module("fc_out", torch::nn::Linear(o.hidden, o.latent_dim()));
}

torch::Tensor LapoLatentPolicyImpl::forward(const torch::Tensor& raw_states) {
  return fc_out(
      torch::leaky_relu(fc2(torch::leaky_relu(fc1(state_norm(raw_states)), leak_)), leak_));
}

LapoDecoderImpl::LapoDecoderImpl(const LapoNetworkOptions& o)
    : leak_(o.leak), reads_state_(o.decoder_reads_state) {
  check_lapo_sizes(o);
  state_norm = register_module("state_norm", nets::Standardizer(lapo_norm_options(o.state_dim)));
  fc1 = register_module("fc1", torch::nn::Linear(o.latent_dim() + (reads_state_ ? o.state_dim : 0),
                                                 o.decoder_hidden1));
  fc2 = register_module("fc2", torch::nn::Linear(o.decoder_hidden1, o.decoder_hidden2));
  fc_out = register_module("fc_out", torch::nn::Linear(o.decoder_hidden2, o.num_actions));
}

torch::Tensor LapoDecoderImpl::forward(const torch::Tensor& latents,
                                       const torch::Tensor& raw_states) {
  const torch::Tensor x = reads_state_ ? torch::cat({latents, state_norm(raw_states)}, 1) : latents;
  return fc_out(torch::leaky_relu(fc2(torch::leaky_relu(fc1(x), leak_)), leak_));
}

}  // namespace ilpo::methods

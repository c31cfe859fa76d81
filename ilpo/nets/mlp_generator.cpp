#include "ilpo/nets/mlp_generator.h"

#include <cmath>

#include <torch/torch.h>

namespace ilpo::nets {

MlpGeneratorImpl::MlpGeneratorImpl(const GeneratorOptions& options) : options_(options) {
  if (options.output_shape.size() != 1 || options.output_shape[0] < 1)
    throw InputError("mlp generator: output_shape must be {D} with D >= 1");
  if (options.latents < 1) throw InputError("mlp generator: latents must be at least 1");
  fc_latent =
      register_module("fc_latent", torch::nn::Linear(options.latents, options.latent_embedding));
  const int64_t first_width = options.state_action_layer ? options.embedding : options.hidden;
  fc_hidden_state =
      register_module("fc_hidden_state", torch::nn::Linear(options.embedding, first_width));
  fc_hidden_latent = register_module(
      "fc_hidden_latent",
      torch::nn::Linear(
          torch::nn::LinearOptions(options.latent_embedding, first_width).bias(false)));
  // Initialise both blocks as one Linear over the concatenation would be (bound 1/sqrt(fan_in)).
  draw_first_layer([](torch::Tensor& weight, torch::Tensor& bias, int64_t fan_in, int64_t) {
    const double bound = 1.0 / std::sqrt(static_cast<double>(fan_in));
    weight.uniform_(-bound, bound);
    if (bias.defined()) bias.uniform_(-bound, bound);
  });
  if (options.state_action_layer)
    fc_state_action_out = register_module("fc_state_action_out",
                                          torch::nn::Linear(options.embedding, options.hidden));
  fc_out = register_module("fc_out", torch::nn::Linear(options.hidden, options.output_shape[0]));
}

void MlpGeneratorImpl::draw_first_layer(const LayerDraw& draw) {
  torch::NoGradGuard no_grad;
  const int64_t fan_in = options_.embedding + options_.latent_embedding;
  const int64_t fan_out = fc_hidden_state->weight.size(0);
  draw(fc_hidden_state->weight, fc_hidden_state->bias, fan_in, fan_out);
  torch::Tensor no_bias;
  draw(fc_hidden_latent->weight, no_bias, fan_in, fan_out);
}

torch::Tensor MlpGeneratorImpl::latent_features() const {
  // fc_latent applied to eye(Z) is its weight's transpose plus the bias: Z x latent_embedding.
  return torch::leaky_relu(fc_latent->weight.t() + fc_latent->bias, options_.leak);
}

torch::Tensor MlpGeneratorImpl::after_first_layer(const torch::Tensor& first) {
  const torch::Tensor hidden =
      options_.state_action_layer
          ? fc_state_action_out->forward(torch::leaky_relu(first, options_.leak))
          : first;
  return torch::leaky_relu(hidden, options_.leak);
}

torch::Tensor MlpGeneratorImpl::forward(const torch::Tensor& embedding,
                                        const std::vector<torch::Tensor>& /*skips*/) {
  const double leak = options_.leak;
  const int64_t batch = embedding.size(0), z = options_.latents, e = options_.embedding;
  const torch::Tensor latent = latent_features();
  const torch::Tensor state = torch::leaky_relu(embedding, leak);
  torch::Tensor hidden;
  if (options_.split_first_layer) {
    // W [s; l] + b = (W_s s + b) + W_l l: B x H and Z x H, summed by broadcasting to B x Z x H.
    hidden = fc_hidden_state(state).unsqueeze(1) + fc_hidden_latent(latent).unsqueeze(0);
  } else {
    const torch::Tensor both =
        torch::cat({state.unsqueeze(1).expand({batch, z, e}),
                    latent.unsqueeze(0).expand({batch, z, options_.latent_embedding})},
                   -1);
    hidden = torch::linear(both, torch::cat({fc_hidden_state->weight, fc_hidden_latent->weight}, 1),
                           fc_hidden_state->bias);
  }
  return fc_out(after_first_layer(hidden));
}

torch::Tensor MlpGeneratorImpl::decode(const torch::Tensor& embedding, const torch::Tensor& latents,
                                       const std::vector<torch::Tensor>& /*skips*/) {
  check_decode_latents(embedding, latents);
  const double leak = options_.leak;
  const int64_t batch = embedding.size(0), k = latents.size(1);
  const torch::Tensor latent_part = fc_hidden_latent(latent_features())
                                        .index_select(0, latents.reshape({-1}))
                                        .view({batch, k, -1});
  const torch::Tensor hidden =
      fc_hidden_state(torch::leaky_relu(embedding, leak)).unsqueeze(1) + latent_part;
  return fc_out(after_first_layer(hidden));
}

}  // namespace ilpo::nets

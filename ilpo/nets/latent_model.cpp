#include "ilpo/nets/latent_model.h"

#include <torch/torch.h>

namespace ilpo::nets {

int64_t LatentModelOptions::observation_size() const {
  int64_t size = 1;
  for (int64_t d : observation_shape) size *= d;
  return size;
}

EncoderOptions LatentModelOptions::encoder_options() const {
  return make_encoder_options(kind, observation_shape, encoder_hidden, embedding, leak);
}

GeneratorOptions LatentModelOptions::generator_options() const {
  GeneratorOptions o;
  o.kind = kind;
  o.embedding = embedding;
  o.latents = latents;
  o.latent_embedding = latent_embedding;
  o.hidden = decoder_hidden;
  o.output_shape = observation_shape;
  o.leak = leak;
  o.split_first_layer = split_first_layer;
  o.state_action_layer = state_action_layer && kind == NetKind::Mlp;
  o.skip_connections = skip_connections && kind == NetKind::Conv;
  return o;
}

LatentPolicyHeadOptions LatentModelOptions::policy_options() const {
  LatentPolicyHeadOptions o;
  o.embedding = embedding;
  o.latents = latents;
  o.leak = leak;
  return o;
}

LatentModelImpl::LatentModelImpl(const LatentModelOptions& options) : options_(options) {
  if (options.observation_shape.empty()) throw InputError("latent model: empty observation_shape");
  encoder = register_module("encoder", make_encoder(options.encoder_options()));
  // The heads read the embedding the encoder actually makes (a conv encoder's size follows from
  // the image, not from options.embedding).
  GeneratorOptions generator_options = options.generator_options();
  generator_options.embedding = encoder->embedding_size();
  generator = register_module("generator", make_generator(generator_options));
  LatentPolicyHeadOptions policy_options = options.policy_options();
  policy_options.embedding = encoder->embedding_size();
  policy = register_module("policy", LatentPolicyHead(policy_options));
  StandardizerOptions norm;
  norm.size = options.observation_size();
  state_norm = register_module("state_norm", Standardizer(norm));
  delta_norm = register_module("delta_norm", Standardizer(norm));
}

LatentModelOutput LatentModelImpl::forward(const torch::Tensor& model_states) {
  EncoderFeatures features = encoder->forward_features(model_states);
  LatentModelOutput out;
  out.embedding = features.embedding;
  out.deltas = generator->forward(out.embedding, features.levels);
  out.logits = policy(out.embedding);
  return out;
}

torch::Tensor LatentModelImpl::predict_deltas(const torch::Tensor& model_states) {
  const EncoderFeatures features = encoder->forward_features(model_states);
  return generator->forward(features.embedding, features.levels);
}

torch::Tensor LatentModelImpl::policy_logits(const torch::Tensor& model_states) {
  return policy(encoder->forward(model_states));
}

torch::Tensor LatentModelImpl::predicted_next_states(const torch::Tensor& raw_states,
                                                     const torch::Tensor& model_deltas) {
  return raw_states.unsqueeze(1) + delta_norm->inverse(model_deltas);
}

void LatentModelImpl::fit_normalization(const torch::Tensor& raw_states,
                                        const torch::Tensor& raw_deltas) {
  state_norm->fit(raw_states);
  delta_norm->fit(raw_deltas);
}

bool LatentModelImpl::normalizes() const {
  torch::NoGradGuard no_grad;
  const auto identity = [](const Standardizer& s) {
    return s->mean().eq(0).all().item<bool>() && s->std().eq(1).all().item<bool>();
  };
  return !(identity(state_norm) && identity(delta_norm));
}

const std::vector<std::string>& mlp_parameter_names() {
  static const std::vector<std::string> names{
      "encoder.fc1.weight",
      "encoder.fc1.bias",
      "encoder.fc2.weight",
      "encoder.fc2.bias",
      "generator.fc_latent.weight",
      "generator.fc_latent.bias",
      "generator.fc_hidden_state.weight",
      "generator.fc_hidden_state.bias",
      "generator.fc_hidden_latent.weight",
      "generator.fc_out.weight",
      "generator.fc_out.bias",
      "policy.fc.weight",
      "policy.fc.bias",
  };
  return names;
}

}  // namespace ilpo::nets

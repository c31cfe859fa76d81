#include "ilpo/methods/ilpo/latent_labeling.h"

#include <algorithm>
#include <cmath>

#include <torch/torch.h>

namespace ilpo::methods {

torch::Tensor latent_distances(nets::LatentModelImpl& model, const torch::Tensor& raw_states,
                               const torch::Tensor& raw_next_states, LabelDistance distance) {
  torch::NoGradGuard no_grad;
  distance = resolve_label_distance(distance, model.options().kind == nets::NetKind::Conv);
  const torch::Tensor states = model.to_model_states(raw_states);
  const torch::Tensor deltas = model.predict_deltas(states);  // B x Z x ...
  if (distance == LabelDistance::State) {
    // ||s' - (s + G)|| in model coordinates is ||Δ_model - G||: the metric L_min assigns by.
    const torch::Tensor target = model.to_model_deltas(raw_next_states - raw_states).flatten(1);
    return (deltas.flatten(2) - target.unsqueeze(1)).square().sum(-1);
  }
  const int64_t batch = raw_states.size(0), z = deltas.size(1);
  const torch::Tensor predicted =
      model.predicted_next_states(raw_states, deltas);  // raw B x Z x ...
  std::vector<int64_t> flat_shape{batch * z};
  for (int64_t d = 1; d < raw_states.dim(); ++d) flat_shape.push_back(raw_states.size(d));
  const torch::Tensor predicted_embedding =
      model.encoder->forward(model.to_model_states(predicted.reshape(flat_shape)))
          .view({batch, z, -1});
  const torch::Tensor next_embedding =
      model.encoder->forward(model.to_model_states(raw_next_states));
  return (predicted_embedding - next_embedding.unsqueeze(1)).square().sum(-1);
}

torch::Tensor latent_policy_fit(const torch::Tensor& distances, const torch::Tensor& latent_probs) {
  return (torch::log1p(distances) * latent_probs).sum(-1);
}

torch::Tensor latent_probabilities(nets::LatentModelImpl& model, const torch::Tensor& raw_states) {
  torch::NoGradGuard no_grad;
  return torch::softmax(model.policy_logits(model.to_model_states(raw_states)), 1);
}

torch::Tensor state_embeddings(nets::LatentModelImpl& model, const torch::Tensor& raw_states) {
  torch::NoGradGuard no_grad;
  return model.encoder->forward(model.to_model_states(raw_states))
      .flatten(1)
      .to(torch::kCPU, torch::kFloat32)
      .contiguous();
}

torch::Tensor closest_latents(nets::LatentModelImpl& model, const torch::Tensor& raw_states,
                              const torch::Tensor& raw_next_states, LabelDistance distance) {
  return latent_distances(model, raw_states, raw_next_states, distance).argmin(1);
}

namespace {

// I(z; a) / H(a) of a latents x actions table of counts (row-major), in nats over nats.
double normalized_information(const std::vector<int64_t>& counts, int64_t num_latents,
                              int64_t num_actions) {
  std::vector<double> latent_total(static_cast<size_t>(num_latents), 0.0);
  std::vector<double> action_total(static_cast<size_t>(num_actions), 0.0);
  double rows = 0.0;
  for (int64_t l = 0; l < num_latents; ++l)
    for (int64_t act = 0; act < num_actions; ++act) {
      const double c = static_cast<double>(counts[static_cast<size_t>(l * num_actions + act)]);
      latent_total[static_cast<size_t>(l)] += c;
      action_total[static_cast<size_t>(act)] += c;
      rows += c;
    }
  double action_entropy = 0.0;
  for (const double c : action_total)
    if (c > 0.0) action_entropy -= c / rows * std::log(c / rows);
  if (action_entropy <= 0.0) return 0.0;
  double information = 0.0;
  for (int64_t l = 0; l < num_latents; ++l)
    for (int64_t act = 0; act < num_actions; ++act) {
      const double c = static_cast<double>(counts[static_cast<size_t>(l * num_actions + act)]);
      if (c > 0.0)
        information += c / rows *
                       std::log(c * rows /
                                (latent_total[static_cast<size_t>(l)] *
                                 action_total[static_cast<size_t>(act)]));
    }
  return std::max(0.0, information / action_entropy);
}

}  // namespace

LabelAgreement label_agreement(const torch::Tensor& latents, const torch::Tensor& actions,
                               int64_t num_latents, int64_t num_actions) {
  LabelAgreement result;
  result.rows = latents.numel();
  result.counts.assign(static_cast<size_t>(num_latents * num_actions), 0);
  result.latent_to_action.assign(static_cast<size_t>(num_latents), -1);
  if (result.rows == 0) return result;
  const torch::Tensor z = latents.to(torch::kCPU, torch::kInt64).contiguous().view(-1);
  const torch::Tensor a = actions.to(torch::kCPU, torch::kInt64).contiguous().view(-1);
  if (a.numel() != result.rows) throw std::invalid_argument("label_agreement: size mismatch");
  const int64_t* zp = z.data_ptr<int64_t>();
  const int64_t* ap = a.data_ptr<int64_t>();
  for (int64_t i = 0; i < result.rows; ++i) {
    if (zp[i] < 0 || zp[i] >= num_latents || ap[i] < 0 || ap[i] >= num_actions)
      throw std::out_of_range("label_agreement: latent or action out of range");
    ++result.counts[static_cast<size_t>(zp[i] * num_actions + ap[i])];
  }
  int64_t agree = 0;
  for (int64_t l = 0; l < num_latents; ++l) {
    int64_t best = -1, best_count = 0;
    for (int64_t act = 0; act < num_actions; ++act) {
      const int64_t c = result.counts[static_cast<size_t>(l * num_actions + act)];
      if (c > best_count) best = act, best_count = c;
    }
    result.latent_to_action[static_cast<size_t>(l)] = best;
    agree += best_count;
  }
  result.agreement = static_cast<double>(agree) / static_cast<double>(result.rows);
  int64_t most_common = 0;
  for (int64_t act = 0; act < num_actions; ++act) {
    int64_t total = 0;
    for (int64_t l = 0; l < num_latents; ++l)
      total += result.counts[static_cast<size_t>(l * num_actions + act)];
    most_common = std::max(most_common, total);
  }
  result.chance = static_cast<double>(most_common) / static_cast<double>(result.rows);
  result.information = normalized_information(result.counts, num_latents, num_actions);
  return result;
}

}  // namespace ilpo::methods

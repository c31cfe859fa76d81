#include "ilpo/ensemble/stacked_latent_model.h"

#include <algorithm>

#include <torch/torch.h>

#include "base/input_error.h"

namespace ilpo::ensemble {
namespace {

// x W^T + b for every copy at once: x K x B x in, W K x out x in, b K x out.
torch::Tensor stacked_linear(const torch::Tensor& x, const torch::Tensor& weight,
                             const torch::Tensor& bias) {
  return torch::baddbmm(bias.unsqueeze(1), x, weight.transpose(1, 2));
}

}  // namespace

StackedLatentModel::StackedLatentModel(const std::vector<nets::LatentModel>& models) {
  if (models.empty()) throw InputError("ensemble: no models to stack");
  options_ = models.front()->options();
  if (options_.kind != nets::NetKind::Mlp)
    throw InputError("ensemble: only the mlp latent model can be stacked, got " +
                     std::string(nets::to_string(options_.kind)));
  copies_ = static_cast<int64_t>(models.size());
  std::vector<std::vector<torch::Tensor>> slices;
  for (const auto& model : models) {
    const auto named = model->named_parameters();
    if (named.size() != nets::mlp_parameter_names().size())
      throw InputError("ensemble: latent model has " + std::to_string(named.size()) +
                       " parameters, expected the mlp model's " +
                       std::to_string(nets::mlp_parameter_names().size()));
    for (size_t i = 0; i < named.size(); ++i) {
      if (named[i].key() != nets::mlp_parameter_names()[i])
        throw InputError("ensemble: unexpected parameter '" + named[i].key() + "' (expected '" +
                         nets::mlp_parameter_names()[i] + "')");
      if (slices.size() <= i) slices.emplace_back();
      if (!slices[i].empty() && slices[i].front().sizes() != named[i].value().sizes())
        throw InputError("ensemble: parameter '" + named[i].key() +
                         "' differs in shape across seeds");
      slices[i].push_back(named[i].value().detach());
    }
  }
  torch::NoGradGuard no_grad;
  names_ = nets::mlp_parameter_names();
  for (const auto& s : slices) parameters_.push_back(torch::stack(s).set_requires_grad(true));
}

const torch::Tensor& StackedLatentModel::get(const char* name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  return parameters_[static_cast<size_t>(it - names_.begin())];
}

torch::Tensor StackedLatentModel::embed(const torch::Tensor& x) const {
  const double leak = options_.leak;
  const torch::Tensor h = torch::leaky_relu(
      stacked_linear(x, get("encoder.fc1.weight"), get("encoder.fc1.bias")), leak);
  return stacked_linear(h, get("encoder.fc2.weight"), get("encoder.fc2.bias"));
}

StackedOutput StackedLatentModel::forward(const torch::Tensor& x) const {
  const double leak = options_.leak;
  const int64_t k = copies_, batch = x.size(1), z = options_.latents;
  const torch::Tensor state = torch::leaky_relu(embed(x), leak);
  // fc_latent applied to eye(Z) is its weight's transpose plus the bias: K x Z x latent_embedding.
  const torch::Tensor latent = torch::leaky_relu(get("generator.fc_latent.weight").transpose(1, 2) +
                                                     get("generator.fc_latent.bias").unsqueeze(1),
                                                 leak);
  // The decoder's first layer split into its state and latent blocks (as MlpGenerator does):
  // K x B x H and K x Z x H, summed by broadcasting to K x B x Z x H.
  const torch::Tensor hidden =
      stacked_linear(state, get("generator.fc_hidden_state.weight"),
                     get("generator.fc_hidden_state.bias"))
          .unsqueeze(2) +
      torch::bmm(latent, get("generator.fc_hidden_latent.weight").transpose(1, 2)).unsqueeze(1);
  const torch::Tensor flat_hidden = torch::leaky_relu(hidden, leak).view({k, batch * z, -1});
  StackedOutput out;
  out.deltas =
      stacked_linear(flat_hidden, get("generator.fc_out.weight"), get("generator.fc_out.bias"))
          .view({k, batch, z, -1});
  out.logits = stacked_linear(state, get("policy.fc.weight"), get("policy.fc.bias"));
  return out;
}

void StackedLatentModel::copy_to(int64_t k, nets::LatentModelImpl& model) const {
  torch::NoGradGuard no_grad;
  auto named = model.named_parameters();
  for (size_t i = 0; i < names_.size(); ++i) named[names_[i]].copy_(parameters_[i][k]);
}

}  // namespace ilpo::ensemble

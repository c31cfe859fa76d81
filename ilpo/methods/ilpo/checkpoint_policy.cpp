#include "ilpo/methods/ilpo/checkpoint_policy.h"

#include <stdexcept>

#include "ilpo/common/device.h"
#include "ilpo/methods/ilpo/latent_labeling.h"
#include "ilpo/methods/saved_policy_network.h"

namespace ilpo::methods {

torch::Tensor ilpo_action_scores(nets::LatentModelImpl& model, nets::ActionRemapImpl& remap,
                                 const torch::Tensor& raw_states, LatentActing acting) {
  torch::NoGradGuard no_grad;
  const torch::Tensor s = model.to_model_states(raw_states);
  const torch::Tensor latent_logits = model.policy_logits(s);
  if (acting == LatentActing::ArgmaxLatent) return remap.forward(s, latent_logits.argmax(1));
  // Σ_z π(z|s) π_ξ(a|z, s): B x Z weights against B x Z x |A| probabilities.
  const torch::Tensor action_probs = torch::softmax(remap.all_latent_logits(s), -1);
  return torch::softmax(latent_logits, 1).unsqueeze(1).bmm(action_probs).squeeze(1);
}

torch::Tensor greedy_ilpo_actions(nets::LatentModelImpl& model, nets::ActionRemapImpl& remap,
                                  const torch::Tensor& raw_states, LatentActing acting,
                                  const OutcomeMemory* memory) {
  const torch::Tensor scores = ilpo_action_scores(model, remap, raw_states, acting);
  if (memory == nullptr) return scores.argmax(1).cpu();
  const torch::Tensor cpu_scores = scores.to(torch::kCPU, torch::kFloat32).contiguous();
  const torch::Tensor embeddings = state_embeddings(model, raw_states);
  if (embeddings.size(1) != memory->embedding_size() || cpu_scores.size(1) != memory->num_actions())
    throw std::invalid_argument("greedy_ilpo_actions: the outcome memory does not fit the model");
  const int64_t rows = raw_states.size(0);
  torch::Tensor actions = torch::empty({rows}, torch::kInt64);
  int64_t* out = actions.data_ptr<int64_t>();
  for (int64_t i = 0; i < rows; ++i)
    out[i] = memory->choose(embeddings.data_ptr<float>() + i * embeddings.size(1),
                            cpu_scores.data_ptr<float>() + i * cpu_scores.size(1));
  return actions;
}

std::unique_ptr<SavedPolicy> load_ilpo_policy(const std::string& step2_path,
                                              const std::string& device) {
  const c10::Device on = common::parse_device(device);
  const auto c =
      std::make_shared<checkpoint::Step2Checkpoint>(checkpoint::load_step2(step2_path, on));
  return make_saved_policy("ilpo", step2_path, c->model->options().observation_shape,
                           c->remap->options().num_actions, on, [c](const torch::Tensor& s) {
                             return greedy_ilpo_actions(*c->model, *c->remap, s, c->acting,
                                                        c->memory.get());
                           });
}

}  // namespace ilpo::methods

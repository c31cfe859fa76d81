#include "ilpo/methods/ilpo/checkpoint_policy.h"

#include <stdexcept>

#include "base/input_error.h"
#include "ilpo/common/device.h"
#include "ilpo/common/observation_tensor.h"
#include "ilpo/methods/ilpo/latent_labeling.h"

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

CheckpointPolicy::CheckpointPolicy(const std::string& step2_path, envs::EnvSpec spec,
                                   const std::string& device)
    : spec_(std::move(spec)), device_(common::parse_device(device)) {
  checkpoint_ = checkpoint::load_step2(step2_path, device_);
  torch::NoGradGuard no_grad;
  // One blank observation through both networks: a checkpoint of another env's shape fails here.
  std::vector<int64_t> probe_shape{1};
  for (int64_t d : common::network_observation_shape(spec_.observation_space))
    probe_shape.push_back(d);
  const auto probe = torch::zeros(probe_shape, torch::kFloat32).to(device_);
  torch::Tensor logits;
  try {
    logits = ilpo_action_scores(*checkpoint_.model, *checkpoint_.remap, probe, checkpoint_.acting);
  } catch (const std::exception&) {  // c10::Error and shape checks of the modules
    throw InputError(step2_path + ": checkpoint does not fit " + spec_.name + "'s observations");
  }
  if (logits.size(1) != spec_.num_actions)
    throw InputError(step2_path + ": checkpoint has " + std::to_string(logits.size(1)) +
                     " actions, " + spec_.name + " has " + std::to_string(spec_.num_actions));
}

int CheckpointPolicy::act_online(const envs::Env&, const envs::Observation& observation) {
  const auto s = common::observation_tensor(observation, 1, spec_.observation_space, device_);
  return static_cast<int>(greedy_ilpo_actions(*checkpoint_.model, *checkpoint_.remap, s,
                                              checkpoint_.acting, checkpoint_.memory.get())
                              .item<int64_t>());
}

void CheckpointPolicy::act_greedy(envs::VectorEnv& envs, std::vector<int>& actions) {
  const auto s = common::observation_tensor(envs.observations(), envs.size(),
                                            spec_.observation_space, device_);
  const torch::Tensor a = greedy_ilpo_actions(*checkpoint_.model, *checkpoint_.remap, s,
                                              checkpoint_.acting, checkpoint_.memory.get());
  common::copy_actions(a, actions);
}

}  // namespace ilpo::methods

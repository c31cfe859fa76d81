#include "ilpo/methods/ilpo/checkpoint_policy.h"

#include "envs/input_error.h"
#include "ilpo/common/device.h"

namespace ilpo::methods {

torch::Tensor greedy_ilpo_actions(nets::LatentModelImpl& model, nets::ActionRemapImpl& remap,
                                  const torch::Tensor& raw_states) {
  torch::NoGradGuard no_grad;
  const torch::Tensor s = model.to_model_states(raw_states);
  const torch::Tensor z = model.policy_logits(s).argmax(1);
  return remap.forward(s, z).argmax(1).cpu();
}

CheckpointPolicy::CheckpointPolicy(const std::string& step2_path, envs::EnvSpec spec, const std::string& device)
    : spec_(std::move(spec)), device_(common::parse_device(device)) {
  checkpoint_ = checkpoint::load_step2(step2_path, device_);
  if (spec_.observation_space.dtype != envs::ObsDtype::Float32)
    throw InputError(step2_path + ": checkpoint policies act on vector observations only (for now)");
  torch::NoGradGuard no_grad;
  const auto probe = torch::zeros({1, spec_.observation_space.size()}, torch::kFloat32).to(device_);
  torch::Tensor actions;
  try {
    actions = greedy_ilpo_actions(*checkpoint_.model, *checkpoint_.remap, probe);
  } catch (const std::exception&) {  // c10::Error and shape checks of the modules
    throw InputError(step2_path + ": checkpoint does not fit " + spec_.name + "'s observations");
  }
  const auto logits = checkpoint_.remap->forward(checkpoint_.model->to_model_states(probe), actions.to(device_));
  if (logits.size(1) != spec_.num_actions)
    throw InputError(step2_path + ": checkpoint has " + std::to_string(logits.size(1)) + " actions, " + spec_.name +
                     " has " + std::to_string(spec_.num_actions));
}

int CheckpointPolicy::act_online(const envs::Env&, const envs::Observation& observation) {
  const auto s = torch::from_blob(const_cast<float*>(observation.values.data()),
                                  {1, static_cast<int64_t>(observation.values.size())}, torch::kFloat32)
                     .to(device_);
  return static_cast<int>(greedy_ilpo_actions(*checkpoint_.model, *checkpoint_.remap, s).item<int64_t>());
}

void CheckpointPolicy::act_greedy(envs::VectorEnv& envs, std::vector<int>& actions) {
  const auto& values = envs.observations().values;
  const auto s = torch::from_blob(const_cast<float*>(values.data()), {envs.size(), spec_.observation_space.size()},
                                  torch::kFloat32)
                     .to(device_);
  const torch::Tensor a = greedy_ilpo_actions(*checkpoint_.model, *checkpoint_.remap, s);
  actions.resize(static_cast<size_t>(envs.size()));
  const int64_t* p = a.data_ptr<int64_t>();
  for (int i = 0; i < envs.size(); ++i) actions[static_cast<size_t>(i)] = static_cast<int>(p[i]);
}

}  // namespace ilpo::methods

#pragma once
/// ILPO's greedy policy, a = argmax π_ξ(a | argmax π(z|s), s), as a free function shared by the
/// learning method and by CheckpointPolicy, which acts from a saved step-2 checkpoint
/// (`ilpo eval`). CheckpointPolicy only acts: it does not learn.

#include <string>

#include "envs/env_spec.h"
#include "ilpo/checkpoint/ilpo_checkpoint.h"
#include "ilpo/methods/method.h"

namespace ilpo::methods {

/// Greedy actions (int64, on the CPU) for raw observation rows N x ... on the model's device.
torch::Tensor greedy_ilpo_actions(nets::LatentModelImpl& model, nets::ActionRemapImpl& remap,
                                  const torch::Tensor& raw_states);

class CheckpointPolicy : public Method {
 public:
  /// Throws ilpo::InputError when the checkpoint cannot be read or does not fit `spec`.
  CheckpointPolicy(const std::string& step2_path, envs::EnvSpec spec,
                   const std::string& device = "cpu");
  std::string name() const override { return "ilpo-checkpoint"; }
  bool learns_online() const override { return false; }
  int act_online(const envs::Env& env, const envs::Observation& observation) override;
  void observe_online(const OnlineTransition&) override {}
  void act_greedy(envs::VectorEnv& envs, std::vector<int>& actions) override;

 private:
  envs::EnvSpec spec_;
  checkpoint::Step2Checkpoint checkpoint_;
  c10::Device device_;
};

}  // namespace ilpo::methods

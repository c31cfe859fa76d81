#pragma once
/// ILPO's greedy policy (LatentActing: a = argmax π_ξ(a | argmax π(z|s), s), or the argmax of
/// Σ_z π(z|s) π_ξ(a | z, s)), as free functions shared by the learning method and by
/// CheckpointPolicy, which acts from a saved step-2 checkpoint as the run that saved it did
/// (`ilpo eval`), with its outcome memory when it had one. CheckpointPolicy only acts: it does not
/// learn.

#include <string>

#include "envs/env_spec.h"
#include "ilpo/methods/ilpo/ilpo_checkpoint.h"
#include "ilpo/methods/method.h"

namespace ilpo::methods {

/// Each action's score, B x |A| on the model's device, for raw observation rows B x ...:
/// ArgmaxLatent: π_ξ's logits for the likeliest latent; Marginal: Σ_z π(z|s) π_ξ(a | z, s).
torch::Tensor ilpo_action_scores(nets::LatentModelImpl& model, nets::ActionRemapImpl& remap,
                                 const torch::Tensor& raw_states, LatentActing acting);
/// Greedy actions (int64, on the CPU): the argmax of ilpo_action_scores, or with a memory
/// (IlpoOptions::outcome_memory) its choice given those scores.
torch::Tensor greedy_ilpo_actions(nets::LatentModelImpl& model, nets::ActionRemapImpl& remap,
                                  const torch::Tensor& raw_states, LatentActing acting,
                                  const OutcomeMemory* memory = nullptr);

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

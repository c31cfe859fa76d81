#pragma once
/// ILPO's greedy policy (LatentActing: a = argmax π_ξ(a | argmax π(z|s), s), or the argmax of
/// Σ_z π(z|s) π_ξ(a | z, s)), as free functions shared by the learning method and by the saved
/// policy of a step-2 checkpoint, which acts as the run that saved it did (`ilpo eval`), with its
/// outcome memory when it had one.

#include <memory>
#include <string>

#include "envs/env_spec.h"
#include "ilpo/methods/ilpo/ilpo_checkpoint.h"
#include "ilpo/methods/method.h"
#include "ilpo/methods/saved_policy.h"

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

/// A step-2 checkpoint (ilpo_step2.pt) as load_policy returns it (MethodRegistration::
/// load_policy). Throws ilpo::InputError when it cannot be read.
std::unique_ptr<SavedPolicy> load_ilpo_policy(const std::string& step2_path,
                                              const std::string& device);

}  // namespace ilpo::methods

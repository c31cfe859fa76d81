#pragma once
/// Behavioural cloning (the paper's BC baseline) as a methods::Method: supervised learning of
/// π(a | s) on the demonstrations' states *and true actions*, the one method here allowed to read
/// them. Offline only: train_offline() runs `epochs` passes of minibatch cross-entropy, and the
/// runner gives the result a flat curve. act_greedy is argmax π, batched over a VectorEnv.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <c10/core/Device.h>

#include "envs/env_spec.h"
#include "ilpo/data/transitions.h"
#include "ilpo/methods/bc/bc_options.h"
#include "ilpo/methods/bc/bc_policy.h"
#include "ilpo/methods/common/classifier_trainer.h"
#include "ilpo/methods/method.h"

namespace ilpo::methods {

class BcMethod : public Method {
 public:
  /// Seeds LibTorch with options.seed and builds the policy (its initial weights depend on the
  /// seed only), sets the thread count. Throws ilpo::InputError for bad options, an observation
  /// space the network cannot read, or demonstrations without actions.
  BcMethod(BcOptions options, envs::EnvSpec spec, data::TransitionSplit demonstrations);

  std::string name() const override { return "bc"; }
  void train_offline() override;
  bool learns_online() const override { return false; }
  int act_online(const envs::Env& env, const envs::Observation& observation) override;
  void observe_online(const OnlineTransition&) override {}
  void act_greedy(envs::VectorEnv& envs, std::vector<int>& actions) override;
  /// bc_epochs, bc_train_loss (last epoch's mean), bc_train_accuracy, bc_val_accuracy.
  std::vector<Metric> metrics() const override;
  /// Writes `dir`/bc.pt (the policy under "policy"); nothing before train_offline.
  void save_checkpoint(const std::string& dir) const override;
  static constexpr const char* kCheckpointFile = "bc.pt";

  BcPolicy policy() const { return policy_; }
  /// Mean loss of each epoch, in order.
  const std::vector<double>& epoch_losses() const { return epoch_losses_; }

 private:
  torch::Tensor greedy_actions(const torch::Tensor& raw_states);

  BcOptions options_;
  envs::EnvSpec spec_;
  data::TransitionSplit demos_;
  c10::Device device_;
  BcPolicy policy_{nullptr};
  std::unique_ptr<ClassifierTrainer> trainer_;
  std::vector<double> epoch_losses_;
  double train_accuracy_, val_accuracy_;
  bool trained_ = false;
};

}  // namespace ilpo::methods

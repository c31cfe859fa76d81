#pragma once
/// Behavioural cloning from observation, BCO(α) (Torabi, Warnell, Stone; IJCAI 2018), as a
/// methods::Method. It sees the demonstrations' states only (their actions are dropped on
/// construction and kept solely for a diagnostic metric) and learns everything else online:
///
///  - phase 0: the first `pre_interactions` interactions take uniformly random actions;
///  - then every iteration (when the interactions so far reach pre_interactions +
///    k * steps_per_iteration): retrain the inverse model f(a | s, s') on all interactions so
///    far, label every demonstration transition (s, s') with argmax f, retrain the policy by
///    behavioural cloning on those labels, and collect the next steps_per_iteration
///    interactions with the policy, epsilon-greedy.
///
/// The runner calls act_online / observe_online once per interaction; the retraining runs inside
/// the observe_online call that completes an iteration, so the budget is exactly the runner's.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <c10/core/Device.h>

#include "envs/env_spec.h"
#include "envs/random.h"
#include "ilpo/data/transitions.h"
#include "ilpo/methods/bco/bco_networks.h"
#include "ilpo/methods/bco/bco_options.h"
#include "ilpo/methods/bco/interaction_buffer.h"
#include "ilpo/methods/common/classifier_trainer.h"
#include "ilpo/methods/method.h"

namespace ilpo::methods {

class BcoMethod : public Method {
 public:
  /// Seeds LibTorch with options.seed and builds both networks, sets the thread count, keeps the
  /// demonstrations' states (fitting the standardisers on them when options.normalize). Throws
  /// ilpo::InputError for bad options, an unreadable observation space or no demonstrations.
  BcoMethod(BcoOptions options, envs::EnvSpec spec, data::TransitionSplit demonstrations);

  std::string name() const override { return "bco"; }
  bool learns_online() const override { return true; }
  int act_online(const envs::Env& env, const envs::Observation& observation) override;
  /// `transition.result.observation` must be the state the action led to (the terminal state
  /// when the episode ended).
  void observe_online(const OnlineTransition& transition) override;
  void act_greedy(envs::VectorEnv& envs, std::vector<int>& actions) override;
  std::vector<Metric> metrics() const override;
  /// Writes `dir`/bco.pt (archives "policy" and "inverse_dynamics"); nothing before the first
  /// iteration.
  void save_checkpoint(const std::string& dir) const override;
  static constexpr const char* kCheckpointFile = "bco.pt";

  int64_t interactions() const { return buffer_.size(); }
  /// Retrainings so far (the first one ends phase 0).
  int64_t iterations() const { return iterations_; }
  /// The latest inverse-model labels of the training demonstrations (int64, CPU; undefined
  /// before the first iteration).
  torch::Tensor demonstration_labels() const;
  BcoPolicy policy() const { return policy_; }
  InverseDynamics inverse_model() const { return inverse_; }

 private:
  void run_iteration();
  torch::Tensor greedy_actions(const torch::Tensor& raw_states);

  BcoOptions options_;
  envs::EnvSpec spec_;
  c10::Device device_;
  std::vector<int64_t> obs_shape_;
  // Demonstrations without their actions: (s, s') on the device.
  torch::Tensor demo_states_, demo_next_states_, val_states_, val_next_states_;
  // The demonstrations' true actions, read by metrics() only (undefined when absent).
  torch::Tensor diagnostic_actions_, diagnostic_val_actions_;
  InverseDynamics inverse_{nullptr};
  BcoPolicy policy_{nullptr};
  std::unique_ptr<ClassifierTrainer> inverse_trainer_, policy_trainer_;
  InteractionBuffer buffer_;
  envs::Rng explore_rng_;
  int64_t iterations_ = 0, explored_ = 0, acted_ = 0;
  torch::Tensor labels_;  // argmax f over the training demonstrations, on the device

  // Diagnostics of the latest iteration (NaN until known).
  double inverse_loss_, policy_loss_, inverse_accuracy_, inverse_heldout_accuracy_,
      label_agreement_, val_label_agreement_;
};

}  // namespace ilpo::methods

#pragma once
/// LAPO, Latent Action Policies (Schmidt and Jiang, "Learning to Act without Actions", ICLR
/// 2024), as a methods::Method, for vector observations.
///
/// train_offline() (demonstration states only):
///  - stage 1: the inverse model q(z | s, s') with a vector-quantised bottleneck and the forward
///    model p(s' | s, z_q) are trained jointly on the forward model's next-state error, the MSE
///    of the standardised change s' - s, plus the VQ losses;
///  - latent behavioural cloning: the latent policy π(z | s) regresses (MSE) the frozen inverse
///    model's latent of each demonstration transition.
/// Online: the decoder π(a | z, s) learns from the agent's own transitions (s, a, s'), as a
/// classifier of a from z = q(s, s') (frozen) and s, one minibatch step per interaction once a
/// batch is stored. Acting: a = argmax π(a | π(z | s), s), a uniformly random action with
/// probability epsilon while training. The demonstrations' actions are dropped on construction
/// and kept only for the diagnostic accuracy columns.

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include <c10/core/Device.h>

#include "envs/env_spec.h"
#include "envs/random.h"
#include "ilpo/common/flat_adam.h"
#include "ilpo/data/transitions.h"
#include "ilpo/methods/lapo/lapo_networks.h"
#include "ilpo/methods/lapo/lapo_options.h"
#include "ilpo/methods/method.h"

namespace ilpo::methods {

/// Stage 1's outcome (NaN where unknown).
struct LapoOfflineSummary {
  double next_state_loss;      ///< mean over the last stage-1 epoch (training rows)
  double val_next_state_loss;  ///< held-out demonstrations, after stage 1
  double commitment_loss;      ///< mean over the last stage-1 epoch
  double perplexity;           ///< code usage over the training demonstrations
  double distinct_codes;       ///< distinct code tuples over the training demonstrations
  double policy_loss;          ///< latent policy, mean over its last epoch
  double val_policy_loss;
};

class LapoMethod : public Method {
 public:
  /// Seeds LibTorch with options.seed and builds the networks, sets the thread count, keeps the
  /// demonstrations' states (fitting the standardisers on them when options.normalize). Throws
  /// ilpo::InputError for bad options, an observation space the networks cannot read or no
  /// demonstrations.
  LapoMethod(LapoOptions options, envs::EnvSpec spec, data::TransitionSplit demonstrations);

  std::string name() const override { return "lapo"; }
  void train_offline() override;
  bool learns_online() const override { return true; }
  int act_online(const envs::Env& env, const envs::Observation& observation) override;
  /// `transition.result.observation` must be the state the action led to.
  void observe_online(const OnlineTransition& transition) override;
  void act_greedy(envs::VectorEnv& envs, std::vector<int>& actions) override;
  std::vector<Metric> metrics() const override;
  /// Writes `dir`/lapo.pt (archives "inverse_model", "forward_model", "latent_policy",
  /// "decoder"); nothing before train_offline.
  void save_checkpoint(const std::string& dir) const override;
  static constexpr const char* kCheckpointFile = "lapo.pt";

  const LapoOfflineSummary& offline_summary() const { return summary_; }
  /// Per-epoch mean next-state loss of stage 1 (training rows).
  const std::vector<double>& stage1_history() const { return stage1_history_; }
  int64_t decoder_updates() const { return decoder_updates_; }
  int64_t buffer_size() const { return static_cast<int64_t>(actions_.size()); }
  LapoInverseModel inverse_model() const { return inverse_; }
  LapoForwardModel forward_model() const { return forward_; }
  LapoLatentPolicy latent_policy() const { return policy_; }
  LapoDecoder decoder() const { return decoder_; }
  /// Next-state loss (the stage-1 objective without the VQ terms) over demonstration rows, in
  /// evaluation mode.
  double next_state_loss(const torch::Tensor& raw_states, const torch::Tensor& raw_next_states);

 private:
  void train_stage1();
  void train_latent_policy();
  /// The latent the policy regresses and the decoder reads, for (s, s') rows, without gradient.
  torch::Tensor target_latents(const torch::Tensor& raw_states,
                               const torch::Tensor& raw_next_states);
  torch::Tensor greedy_actions(const torch::Tensor& raw_states);
  void decoder_step();
  void require_trained(const char* what) const;
  /// A fresh permutation of 0..n-1 drawn from `rng`.
  static std::vector<int64_t> permutation(int64_t n, envs::Rng& rng);

  LapoOptions options_;
  envs::EnvSpec spec_;
  c10::Device device_;
  int64_t state_dim_ = 0;
  torch::Tensor demo_states_, demo_next_states_, val_states_, val_next_states_;
  torch::Tensor diagnostic_states_, diagnostic_next_states_, diagnostic_actions_;
  LapoInverseModel inverse_{nullptr};
  LapoForwardModel forward_{nullptr};
  LapoLatentPolicy policy_{nullptr};
  LapoDecoder decoder_{nullptr};
  std::unique_ptr<common::FlatAdam> stage1_optimizer_, policy_optimizer_, decoder_optimizer_;
  envs::Rng stage1_rng_, policy_rng_, explore_rng_, decoder_rng_;
  bool trained_ = false;
  LapoOfflineSummary summary_;
  std::vector<double> stage1_history_;

  // The decoder's buffer of the agent's transitions: raw state, latent, action per row.
  std::vector<float> buffer_states_, buffer_latents_;
  std::vector<int64_t> actions_, order_;
  std::deque<double> recent_decoder_losses_;
  int64_t decoder_updates_ = 0, explored_ = 0, acted_ = 0;
};

}  // namespace ilpo::methods

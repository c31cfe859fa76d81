#pragma once
/// ILPO (Edwards et al., ICML 2019) as a methods::Method.
///
/// train_offline() runs step 1 on the demonstrations (or loads a step-1 checkpoint). Online,
/// act_online picks z* = argmax π(z|s), a = argmax π_ξ(a|z*, s), and a uniformly random action
/// with probability epsilon; observe_online labels the transition with the closest latent, stores
/// (s, z, a) and takes one remapping step once a batch is stored. act_greedy is the same policy
/// without exploration, batched over all copies of a VectorEnv in one forward pass.

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <c10/core/Device.h>

#include "envs/env.h"
#include "envs/env_spec.h"
#include "envs/random.h"
#include "ilpo/data/transitions.h"
#include "ilpo/methods/ilpo/ilpo_options.h"
#include "ilpo/methods/ilpo/outcome_memory.h"
#include "ilpo/methods/ilpo/remap_learner.h"
#include "ilpo/methods/ilpo/step1_trainer.h"
#include "ilpo/methods/method.h"
#include "ilpo/nets/action_remap.h"
#include "ilpo/nets/latent_model.h"

namespace ilpo::methods {

class IlpoMethod : public Method {
 public:
  /// Seeds LibTorch with options.seed and builds both networks (so their initial weights depend
  /// on the seed only), sets the thread count, and keeps the demonstrations for train_offline.
  /// Throws ilpo::InputError for bad options or an observation space the networks cannot read.
  IlpoMethod(IlpoOptions options, envs::EnvSpec spec, data::TransitionSplit demonstrations);

  std::string name() const override { return "ilpo"; }
  void train_offline() override;
  bool learns_online() const override { return true; }
  int act_online(const envs::Env& env, const envs::Observation& observation) override;
  /// `transition.result.observation` must be the state the action led to (the terminal state
  /// when the episode ended), not the first state of the next episode.
  void observe_online(const OnlineTransition& transition) override;
  /// With options.reset_on_misfit: whether the transition just observed did not fit while an
  /// action is untried at its state.
  bool ends_training_episode() const override { return ends_episode_; }
  void act_greedy(envs::VectorEnv& envs, std::vector<int>& actions) override;
  std::vector<Metric> metrics() const override;

  /// Makes train_offline stream step 1's minibatches from `dataset_dir`'s HDF5 file (episodes
  /// `train_episodes`, empty: all) instead of reading the in-memory training transitions, which
  /// may then be empty; the validation transitions stay in memory (keep them a bounded subset).
  /// Image observations only (set before train_offline).
  void stream_step1_from(std::string dataset_dir, std::vector<int64_t> train_episodes);

  /// Called after every step-1 epoch (set before train_offline).
  void set_epoch_callback(Step1EpochCallback callback) { epoch_callback_ = std::move(callback); }
  void set_offline_progress(std::function<void()> callback) override {
    set_epoch_callback([callback](const Step1EpochStats&) { callback(); });
  }
  /// Step 1 (save_step1); loading it is options.step1_checkpoint's.
  void save_offline(const std::string& path) const override { save_step1(path); }
  void load_offline_from(const std::string& path) override { options_.step1_checkpoint = path; }
  const std::vector<Step1EpochStats>& step1_history() const { return step1_history_; }
  const Step1Summary& step1_summary() const { return step1_summary_; }
  /// Writes step 1 (networks, normalisation, summary) to `path` (after train_offline).
  void save_step1(const std::string& path) const;
  /// Writes steps 1 and 2 to `path`.
  void save_step2(const std::string& path) const;
  /// Writes `dir`/ilpo_step1.pt (reusable as options.step1_checkpoint) and `dir`/ilpo_step2.pt
  /// (checkpoint::load_step2); nothing before train_offline.
  void save_checkpoint(const std::string& dir) const override;
  static constexpr const char* kStep1CheckpointFile = "ilpo_step1.pt";
  static constexpr const char* kStep2CheckpointFile = "ilpo_step2.pt";

  const IlpoOptions& options() const { return options_; }
  int64_t num_latents() const { return latents_; }
  nets::LatentModel latent_model() const { return model_; }
  nets::ActionRemap action_remap() const { return remap_; }
  const RemapLearner* remap_learner() const { return learner_.get(); }

 private:
  /// Greedy actions for raw observation rows (N x ...), as int64 on the CPU.
  torch::Tensor greedy_actions(const torch::Tensor& raw_states);
  /// Trains `model` with step 1's options and the given data order; sets step1_history_.
  Step1Summary train_step1(nets::LatentModel& model, uint64_t shuffle_seed);
  /// Step 1 of model_, then of options_.step1_restarts - 1 more initialisations; keeps the one
  /// with the lowest held-out L_min + L_exp in model_ and step1_summary_.
  void train_step1_with_restarts();
  void compute_offline_diagnostics();
  /// Sets up the outcome memory's thresholds from the validation demonstrations.
  void start_outcome_memory();
  void require_trained(const char* what) const;

  IlpoOptions options_;
  envs::EnvSpec spec_;
  data::TransitionSplit demos_;
  c10::Device device_;
  int64_t latents_ = 0;
  std::vector<int64_t> obs_shape_;  ///< what the networks read: {D}, or {C, H, W} for images
  bool images_ = false;
  std::string stream_dir_;
  std::vector<int64_t> stream_episodes_;
  nets::LatentModel model_{nullptr};
  nets::ActionRemap remap_{nullptr};
  std::unique_ptr<RemapLearner> learner_;
  std::optional<OutcomeMemory> memory_;  ///< with options_.outcome_memory, after train_offline
  envs::Rng explore_rng_;
  /// P(the last act_online's action | its state) under the ε-greedy policy, and that action:
  /// observe_online's row weight with remap_importance_weights.
  double last_action_probability_ = 1.0;
  int last_action_ = -1;
  bool ends_episode_ = false;  ///< ends_training_episode(), set by observe_online
  int64_t misfit_resets_ = 0;  ///< transitions after which reset_on_misfit ended the episode
  Step1EpochCallback epoch_callback_;
  std::vector<Step1EpochStats> step1_history_;
  Step1Summary step1_summary_;
  bool trained_ = false;

  // Diagnostics (never used for training).
  std::optional<double> val_label_agreement_, val_label_chance_, val_label_information_,
      val_policy_top_share_;
  std::deque<double> recent_losses_;
  int64_t explored_ = 0, acted_ = 0;
};

}  // namespace ilpo::methods

#pragma once
/// The one interface the runner drives: ILPO, BC, BCO, random and expert all implement it, so
/// there is a single experiment loop and a single learning-curve format.
///
/// The runner's loop: `train_offline` once; then, for interaction t = 0 .. budget-1, evaluate
/// the greedy policy whenever t % eval_every == 0 (and once more at t = budget), call
/// `act_online` for the training env's current observation, step the env, and hand the result to
/// `observe_online`. Methods with `learns_online() == false` are evaluated but never stepped:
/// their curve is flat over interactions.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "envs/env.h"
#include "envs/vector_env.h"

namespace ilpo::methods {

/// A named number reported by a method (a loss, an accuracy), written as a CSV column.
struct Metric {
  std::string name;
  double value = 0.0;
};

/// One environment interaction as the learner sees it.
struct OnlineTransition {
  const envs::Observation& observation;  ///< before the step
  int action = 0;
  const envs::StepResult& result;  ///< reward, flags, and the next observation
};

class Method {
 public:
  virtual ~Method() = default;
  virtual std::string name() const = 0;

  /// Learning that needs no environment (ILPO step 1, BC). Called once, before any interaction.
  virtual void train_offline() {}
  /// Called at safe points of train_offline (ILPO: after every step-1 epoch); it may throw to
  /// stop training (an interrupt), which discards the method. Set before train_offline.
  virtual void set_offline_progress(std::function<void()> callback) {}

  /// For methods whose registration names an offline_checkpoint_file: writes what
  /// train_offline learned to `path`, so that a resumed run, or a later seed sharing it, loads it
  /// instead of training again. Only the offline phase: a file with an untrained online part
  /// would look like a usable policy.
  virtual void save_offline(const std::string& path) const {}
  /// Makes train_offline load the offline phase saved at `path` instead of training it.
  virtual void load_offline_from(const std::string& path) {}

  /// Whether the method learns from environment interactions (ILPO step 2, BCO).
  virtual bool learns_online() const = 0;
  /// The action to take in the training env (exploration included).
  virtual int act_online(const envs::Env& env, const envs::Observation& observation) = 0;
  /// Feedback for the action just taken.
  virtual void observe_online(const OnlineTransition& transition) = 0;

  /// Whether the method asks to end the training episode after the transition it just observed
  /// (IlpoOptions::reset_on_misfit). The runner resets the environment as at a truncation; the
  /// reset costs no interaction.
  virtual bool ends_training_episode() const { return false; }

  /// Greedy actions for every copy of `envs` (evaluation), written into `actions`.
  virtual void act_greedy(envs::VectorEnv& envs, std::vector<int>& actions) = 0;

  /// Numbers worth a column in the learning curve (losses, label accuracy), as of now.
  virtual std::vector<Metric> metrics() const { return {}; }

  /// Saves whatever the method learned under `dir` (which exists), loadable by `ilpo eval`.
  /// Methods without parameters save nothing.
  virtual void save_checkpoint(const std::string& dir) const {}
};

}  // namespace ilpo::methods

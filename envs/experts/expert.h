#pragma once
/// A demonstrator: picks an action for the current state of an environment. Scripted
/// controllers read only the observation; a planner may clone the env and search.

#include <memory>
#include <string>
#include <vector>

#include "envs/env.h"

namespace ilpo::envs {

class Expert {
 public:
  virtual ~Expert() = default;
  virtual std::string name() const = 0;
  /// Called at the start of every episode (planners drop their cached plan here).
  virtual void begin_episode() {}
  /// The expert's action in `env`'s current state, whose observation is `observation`.
  virtual int act(const Env& env, const Observation& observation) = 0;
};

/// Experts available for an environment, by name ("scripted" for the classic-control tasks).
std::vector<std::string> expert_names(const std::string& env_name);
/// Throws ilpo::InputError for an expert that does not exist for that environment.
std::unique_ptr<Expert> make_expert(const std::string& expert_name, const EnvSpec& spec);

}  // namespace ilpo::envs

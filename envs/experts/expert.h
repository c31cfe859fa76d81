#pragma once
/// A demonstrator: picks an action for the current state of an environment. Scripted
/// controllers read only the observation; a planner may clone the env and search.

#include <functional>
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

/// One expert for one environment, registered like an environment (envs/registry.h): a name
/// that configs use (demos.generate.expert), a description, and a factory.
struct ExpertRegistration {
  std::string env;   ///< the registered environment it demonstrates
  std::string name;  ///< e.g. "scripted", "planner"
  std::string description;
  std::function<std::unique_ptr<Expert>(const EnvSpec&)> factory;
};

/// Experts by (environment, name). The built-in ones are registered on first use of
/// expert_registry(), the same way a user's are: `expert_registry().add({...})` before the
/// config that names it is loaded.
class ExpertRegistry {
 public:
  /// Throws std::logic_error when (env, name) is registered already.
  void add(ExpertRegistration registration);
  /// Names registered for `env_name`, in registration order.
  std::vector<std::string> names(const std::string& env_name) const;
  /// Throws ilpo::InputError for an expert that does not exist for spec's environment, naming
  /// those that do.
  std::unique_ptr<Expert> make(const std::string& expert_name, const EnvSpec& spec) const;
  const std::vector<ExpertRegistration>& registrations() const { return registrations_; }

 private:
  std::vector<ExpertRegistration> registrations_;
};

/// The process-wide registry, with the built-in experts registered on first use.
ExpertRegistry& expert_registry();
/// Adds the scripted classic-control experts and the CoinRun planner.
void register_builtin_experts(ExpertRegistry& registry);

/// Experts available for an environment, by name ("scripted" for the classic-control tasks).
inline std::vector<std::string> expert_names(const std::string& env_name) {
  return expert_registry().names(env_name);
}
/// Throws ilpo::InputError for an expert that does not exist for that environment.
inline std::unique_ptr<Expert> make_expert(const std::string& expert_name, const EnvSpec& spec) {
  return expert_registry().make(expert_name, spec);
}

}  // namespace ilpo::envs

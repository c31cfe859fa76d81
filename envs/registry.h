#pragma once
/// Environments by name. Each registration declares its parameters with defaults, so unknown
/// names and parameters are rejected with the list of valid ones, and `ilpo envs list` can show
/// them. Registration is an explicit call (`register_builtin_envs`), never a static initialiser:
/// the linker drops unreferenced objects from static libraries.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "envs/env.h"
#include "envs/env_params.h"

namespace ilpo::envs {

struct ParamDecl {
  std::string name;
  std::string default_value;
  std::string help;
};

struct EnvRegistration {
  std::string name;
  std::string description;
  std::vector<ParamDecl> params;
  /// Builds the env from a reader over the full parameter set (declared defaults filled in).
  std::function<std::unique_ptr<Env>(const ParamReader&)> factory;
};

class EnvRegistry {
 public:
  /// Every registration also accepts this parameter: 0 keeps the env's registered time limit.
  static constexpr const char* kMaxEpisodeStepsParam = "max_episode_steps";

  void add(EnvRegistration registration);
  /// Throws InputError for an unknown name or parameter, naming the valid ones.
  std::unique_ptr<Env> make(const std::string& name, const EnvParams& params = {}) const;
  const EnvRegistration& find(const std::string& name) const;
  std::vector<std::string> names() const;
  const std::vector<EnvRegistration>& registrations() const { return registrations_; }

 private:
  std::vector<EnvRegistration> registrations_;
};

/// The process-wide registry, with the built-in environments registered on first use.
EnvRegistry& env_registry();
/// Adds CartPole-v0/v1, Acrobot-v1, MountainCar-v0 (and whatever later built-ins join them).
void register_builtin_envs(EnvRegistry& registry);

inline std::unique_ptr<Env> make_env(const std::string& name, const EnvParams& params = {}) {
  return env_registry().make(name, params);
}

}  // namespace ilpo::envs

namespace ilpo::envs {
/// The time limit an env built from `params` should use: the common override when it is set,
/// else the registered one.
int resolve_time_limit(const ParamReader& params, int registered_limit);
}  // namespace ilpo::envs

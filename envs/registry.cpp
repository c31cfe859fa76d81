#include "envs/registry.h"

#include <algorithm>

#include "base/input_error.h"
#include "base/process_registry.h"

namespace ilpo::envs {

namespace {
std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}
}  // namespace

void EnvRegistry::add(EnvRegistration registration) {
  for (const auto& existing : registrations_)
    if (existing.name == registration.name)
      throw std::logic_error("environment '" + registration.name + "' registered twice");
  registration.params.push_back(
      {kMaxEpisodeStepsParam, "0", "time limit override; 0 keeps the registered limit"});
  registrations_.push_back(std::move(registration));
}

const EnvRegistration& EnvRegistry::find(const std::string& name) const {
  for (const auto& r : registrations_)
    if (r.name == name) return r;
  throw InputError("unknown environment '" + name + "'; registered: " + join(names()));
}

std::vector<std::string> EnvRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& r : registrations_) out.push_back(r.name);
  return out;
}

std::unique_ptr<Env> EnvRegistry::make(const std::string& name, const EnvParams& params) const {
  const EnvRegistration& r = find(name);
  EnvParams full;
  std::vector<std::string> declared;
  for (const auto& p : r.params) {
    full[p.name] = p.default_value;
    declared.push_back(p.name);
  }
  for (const auto& [key, value] : params) {
    if (!full.count(key))
      throw InputError(name + ": unknown parameter '" + key + "'; valid: " + join(declared));
    full[key] = value;
  }
  return r.factory(ParamReader(name, full));
}

EnvRegistry& env_registry() {
  return process_registry<EnvRegistry, register_builtin_envs>();
}

}  // namespace ilpo::envs

namespace ilpo::envs {
int resolve_time_limit(const ParamReader& params, int registered_limit) {
  const int value = params.get_int(EnvRegistry::kMaxEpisodeStepsParam);
  if (value < 0)
    throw InputError(std::string("parameter '") + EnvRegistry::kMaxEpisodeStepsParam +
                     "' must be >= 0, got " + std::to_string(value));
  return value > 0 ? value : registered_limit;
}
}  // namespace ilpo::envs

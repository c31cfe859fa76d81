#include <stdexcept>

#include "base/input_error.h"
#include "base/process_registry.h"
#include "envs/experts/coinrun_planner.h"
#include "envs/experts/expert.h"
#include "envs/experts/scripted_experts.h"

namespace ilpo::envs {

namespace {
template <class T>
std::function<std::unique_ptr<Expert>(const EnvSpec&)> factory() {
  return [](const EnvSpec&) { return std::make_unique<T>(); };
}
}  // namespace

void ExpertRegistry::add(ExpertRegistration registration) {
  for (const auto& existing : registrations_)
    if (existing.env == registration.env && existing.name == registration.name)
      throw std::logic_error("expert '" + registration.name + "' for " + registration.env +
                             " registered twice");
  registrations_.push_back(std::move(registration));
}

std::vector<std::string> ExpertRegistry::names(const std::string& env_name) const {
  std::vector<std::string> names;
  for (const auto& r : registrations_)
    if (r.env == env_name) names.push_back(r.name);
  return names;
}

std::unique_ptr<Expert> ExpertRegistry::make(const std::string& expert_name,
                                             const EnvSpec& spec) const {
  for (const auto& r : registrations_)
    if (r.env == spec.name && r.name == expert_name) return r.factory(spec);
  std::string list;
  for (const auto& n : names(spec.name)) list += (list.empty() ? "" : ", ") + n;
  throw InputError("unknown expert '" + expert_name + "' for " + spec.name +
                   "; available: " + (list.empty() ? "none" : list));
}

void register_builtin_experts(ExpertRegistry& registry) {
  const char* scripted = "a hand-written controller of the observation";
  registry.add({"CartPole-v0", "scripted", scripted, factory<CartPoleExpert>()});
  registry.add({"CartPole-v1", "scripted", scripted, factory<CartPoleExpert>()});
  registry.add({"Acrobot-v1", "scripted", scripted, factory<AcrobotExpert>()});
  registry.add({"MountainCar-v0", "scripted", scripted, factory<MountainCarExpert>()});
  registry.add({"CoinRun", "planner", "a search over cloned game states to the coin",
                factory<CoinRunPlanner>()});
}

ExpertRegistry& expert_registry() {
  return process_registry<ExpertRegistry, register_builtin_experts>();
}

}  // namespace ilpo::envs

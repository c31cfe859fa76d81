#include <functional>

#include "envs/experts/coinrun_planner.h"
#include "envs/experts/expert.h"
#include "envs/experts/scripted_experts.h"
#include "envs/input_error.h"

namespace ilpo::envs {

namespace {
struct ExpertEntry {
  std::string env;
  std::string expert;
  std::function<std::unique_ptr<Expert>()> make;
};

template <class T>
std::function<std::unique_ptr<Expert>()> factory() {
  return [] { return std::make_unique<T>(); };
}

const std::vector<ExpertEntry>& expert_table() {
  static const std::vector<ExpertEntry> table = {
      {"CartPole-v0", "scripted", factory<CartPoleExpert>()},
      {"CartPole-v1", "scripted", factory<CartPoleExpert>()},
      {"Acrobot-v1", "scripted", factory<AcrobotExpert>()},
      {"MountainCar-v0", "scripted", factory<MountainCarExpert>()},
      {"CoinRun", "planner", factory<CoinRunPlanner>()},
  };
  return table;
}
}  // namespace

std::vector<std::string> expert_names(const std::string& env_name) {
  std::vector<std::string> names;
  for (const auto& e : expert_table())
    if (e.env == env_name) names.push_back(e.expert);
  return names;
}

std::unique_ptr<Expert> make_expert(const std::string& expert_name, const EnvSpec& spec) {
  for (const auto& e : expert_table())
    if (e.env == spec.name && e.expert == expert_name) return e.make();
  std::string list;
  for (const auto& n : expert_names(spec.name)) list += (list.empty() ? "" : ", ") + n;
  throw InputError("unknown expert '" + expert_name + "' for " + spec.name +
                   "; available: " + (list.empty() ? "none" : list));
}

}  // namespace ilpo::envs

#include "experiments/config/experiment_config.h"

#include <algorithm>

#include "base/input_error.h"
#include "envs/experts/expert.h"
#include "envs/registry.h"
#include "ilpo/common/device.h"

namespace ilpo::config {

namespace {
/// One method's section of the tree, by key within it.
class SectionSource : public methods::OptionSource {
 public:
  SectionSource(const ConfigTree& tree, std::string section)
      : tree_(tree), prefix_(std::move(section) + ".") {}
  int64_t get_int(const std::string& key) const override { return tree_.get_int(prefix_ + key); }
  double get_double(const std::string& key) const override {
    return tree_.get_double(prefix_ + key);
  }
  bool get_bool(const std::string& key) const override { return tree_.get_bool(prefix_ + key); }
  std::string get_string(const std::string& key) const override {
    return tree_.get_string(prefix_ + key);
  }

 private:
  const ConfigTree& tree_;
  std::string prefix_;
};
}  // namespace

ExperimentConfig to_experiment_config(const ConfigTree& tree, const std::string& default_name) {
  ExperimentConfig c;
  c.name = tree.get_string("name");
  if (c.name.empty()) c.name = default_name;
  if (!is_valid_run_name(c.name))
    throw InputError(tree.source() + ": the run name '" + c.name + "' (from the config file's " +
                     "name) cannot name a results folder; set `name:` (" +
                     describe_allowed(*find_key("name")) + ")");
  c.method = tree.get_string("method");
  c.registration = &methods::method_registry().find(c.method);  // the schema's choices
  c.seeds = tree.get_seeds("seeds");
  c.common.device = tree.get_string("device");
  c.common.threads = static_cast<int>(tree.get_int("threads"));
  c.ensemble = tree.get_string("ensemble");

  c.env.name = tree.get_string("env.name");
  c.env.params = tree.get_map("env.params");
  envs::EnvSpec spec;
  try {
    const auto env = envs::make_env(c.env.name, c.env.params);  // validates name and parameters
    spec = env->spec();
    c.demos.expert = tree.get_string("demos.generate.expert");
    c.demos.path = tree.get_string("demos.path");
    // The expert must exist when it acts (method expert) or generates demonstrations.
    const bool generates = c.demos.path.empty() && c.uses_demonstrations();
    if (generates || c.registration->acts_as_expert) envs::make_expert(c.demos.expert, spec);
  } catch (const InputError& e) {
    throw InputError(tree.source() + ": " + e.what());
  }
  c.demos.steps = tree.get_int("demos.generate.steps");
  c.demos.noise = tree.get_double("demos.generate.noise");
  c.demos.seed = static_cast<uint64_t>(tree.get_int("demos.generate.seed"));
  c.demos.cache_dir = tree.get_string("demos.cache_dir");
  c.demos.validation_fraction = tree.get_double("demos.validation_fraction");

  c.schedule.interactions = tree.get_int("schedule.interactions");
  c.schedule.eval_every = tree.get_int("schedule.eval_every");
  c.schedule.eval_episodes = static_cast<int>(tree.get_int("schedule.eval_episodes"));
  c.schedule.eval_epsilon = tree.get_double("schedule.eval_epsilon");
  c.schedule.eval_max_steps = tree.get_int("schedule.eval_max_steps");
  c.schedule.greedy_eval_episodes = static_cast<int>(tree.get_int("schedule.greedy_eval_episodes"));
  c.schedule.train_episode_steps = tree.get_int("schedule.train_episode_steps");
  c.schedule.reset_at_eval = tree.get_bool("schedule.reset_at_eval");

  c.common.net_kind = nets::parse_net_kind(tree.get_string("net"));
  const methods::MethodRegistration& method = *c.registration;
  c.method_options = method.read_options
                         ? method.read_options(SectionSource(tree, method.name), c.common)
                         : std::any();
  if (!method.offline_checkpoint_key.empty())
    c.offline_checkpoint = tree.get_string(method.name + "." + method.offline_checkpoint_key);
  if (!method.share_offline_key.empty())
    c.share_offline = tree.get_bool(method.name + "." + method.share_offline_key);

  // Only the chosen method's options must hold together; the others are never used. Checked
  // here, with the environment and the device, so that a run refuses them before it generates
  // demonstrations or writes anything.
  try {
    common::resolve_device(c.common.device);
    if (method.validate)
      method.validate(c.method_options, {spec, c.uses_demonstrations() && c.demos.path.empty(),
                                         c.demos.steps, c.demos.validation_fraction});
  } catch (const InputError& e) {
    throw InputError(tree.source() + ": " + e.what());
  }
  return c;
}

}  // namespace ilpo::config

#include "experiments/config/experiment_config.h"

#include <algorithm>

#include "envs/experts/expert.h"
#include "envs/input_error.h"
#include "envs/registry.h"
#include "ilpo/common/device.h"
#include "ilpo/methods/observation_fit.h"

namespace ilpo::config {

ExperimentConfig to_experiment_config(const ConfigTree& tree, const std::string& default_name) {
  ExperimentConfig c;
  c.name = tree.get_string("name");
  if (c.name.empty()) c.name = default_name;
  if (!is_valid_run_name(c.name))
    throw InputError(tree.source() + ": the run name '" + c.name + "' (from the config file's " +
                     "name) cannot name a results folder; set `name:` (" +
                     describe_allowed(*find_key("name")) + ")");
  c.method = tree.get_string("method");
  c.seeds = tree.get_seeds("seeds");
  c.device = tree.get_string("device");
  c.threads = static_cast<int>(tree.get_int("threads"));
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
    const bool uses_demos = c.method == "ilpo" || c.method == "bc" || c.method == "bco";
    const bool generates = c.demos.path.empty() && uses_demos;
    if (generates || c.method == "expert") envs::make_expert(c.demos.expert, spec);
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
  c.schedule.train_episode_steps = tree.get_int("schedule.train_episode_steps");
  c.schedule.reset_at_eval = tree.get_bool("schedule.reset_at_eval");

  const nets::NetKind net_kind = nets::parse_net_kind(tree.get_string("ilpo.net"));
  methods::IlpoOptions& o = c.ilpo;
  o.net_kind = net_kind;
  o.latent_actions = static_cast<int>(tree.get_int("ilpo.latent_actions"));
  o.skip_connections = tree.get_bool("ilpo.skip_connections");
  o.state_action_layer = tree.get_bool("ilpo.state_action_layer");
  o.init = nets::parse_weight_init(tree.get_string("ilpo.init"));
  o.step1_epochs = static_cast<int>(tree.get_int("ilpo.epochs"));
  o.step1_batch_size = tree.get_int("ilpo.batch_size");
  o.step1_adam.lr = tree.get_double("ilpo.lr");
  o.step1_adam.beta1 = tree.get_double("ilpo.beta1");
  o.normalise = tree.get_bool("ilpo.normalize");
  o.step1_restarts = static_cast<int>(tree.get_int("ilpo.step1_restarts"));
  o.step1_checkpoint = tree.get_string("ilpo.step1_checkpoint");
  o.step2_batch_size = tree.get_int("ilpo.remap_batch_size");
  o.step2_adam.lr = tree.get_double("ilpo.remap_lr");
  o.epsilon = tree.get_double("ilpo.epsilon");
  o.remap_importance_weights = tree.get_bool("ilpo.remap_importance_weights");
  o.outcome_memory = tree.get_bool("ilpo.outcome_memory");
  o.remap_fitting_rows = tree.get_bool("ilpo.remap_fitting_rows");
  o.reset_on_misfit = tree.get_bool("ilpo.reset_on_misfit");
  o.acting = methods::parse_latent_acting(tree.get_string("ilpo.act"));
  o.label_distance = methods::parse_label_distance(tree.get_string("ilpo.label_distance"));
  o.threads = c.threads;
  o.device = c.device;
  c.share_step1 = tree.get_bool("ilpo.share_step1");

  // The baselines share ILPO's network family, so an encoder variant reaches every method.
  methods::BcOptions& bc = c.bc;
  bc.net_kind = net_kind;
  bc.epochs = static_cast<int>(tree.get_int("bc.epochs"));
  bc.batch_size = tree.get_int("bc.batch_size");
  bc.adam.lr = tree.get_double("bc.lr");
  bc.normalise = tree.get_bool("bc.normalize");
  bc.threads = c.threads;
  bc.device = c.device;

  methods::BcoOptions& bco = c.bco;
  bco.net_kind = net_kind;
  bco.pre_interactions = tree.get_int("bco.pre_interactions");
  bco.steps_per_iteration = tree.get_int("bco.steps_per_iteration");
  bco.inverse_updates = tree.get_int("bco.inverse_updates");
  bco.policy_updates = tree.get_int("bco.policy_updates");
  bco.batch_size = tree.get_int("bco.batch_size");
  bco.adam.lr = tree.get_double("bco.lr");
  bco.epsilon = tree.get_double("bco.epsilon");
  bco.normalise = tree.get_bool("bco.normalize");
  bco.threads = c.threads;
  bco.device = c.device;

  // Only the chosen method's options must hold together; the others are never used. Checked
  // here, with the environment and the device, so that a run refuses them before it generates
  // demonstrations or writes anything.
  try {
    common::resolve_device(c.device);
    if (c.method == "bc") {
      methods::validate(c.bc);
      methods::check_observation_fit("bc", c.bc.net_kind, c.bc.normalise, spec);
    }
    if (c.method == "bco") {
      methods::validate(c.bco);
      methods::check_observation_fit("bco", c.bco.net_kind, c.bco.normalise, spec);
    }
    if (c.method == "ilpo") {
      methods::validate(c.ilpo);
      methods::check_observation_fit("ilpo", c.ilpo.net_kind, c.ilpo.normalise, spec);
      // Generation collects whole episodes until it has at least `steps` transitions, so it
      // holds fewer than steps + one episode (the validation episodes drawn from them); a
      // dataset file is counted when the run loads it.
      const int64_t most = c.demos.steps + std::max(spec.max_episode_steps - 1, 0);
      if (c.demos.path.empty() && c.ilpo.step1_batch_size > most)
        throw InputError("ilpo.batch_size: " + std::to_string(c.ilpo.step1_batch_size) +
                         " is more than the at most " + std::to_string(most) +
                         " transitions that demos.generate.steps " + std::to_string(c.demos.steps) +
                         " generates on " + spec.name);
    }
    if (c.method == "ilpo" && c.ilpo.outcome_memory && c.demos.validation_fraction <= 0.0)
      throw InputError(
          "ilpo.outcome_memory: needs validation demonstrations to set its thresholds, and "
          "demos.validation_fraction is 0");
  } catch (const InputError& e) {
    throw InputError(tree.source() + ": " + e.what());
  }
  return c;
}

}  // namespace ilpo::config

// ILPO's registration: its config section `ilpo`, its checks, its factory, its saved step 1
// and the step-1 ensemble.

#include <algorithm>

#include "base/input_error.h"
#include "ilpo/ensemble/train_step1_ensemble.h"
#include "ilpo/methods/ilpo/checkpoint_policy.h"
#include "ilpo/methods/ilpo/ilpo_checkpoint.h"
#include "ilpo/methods/ilpo/ilpo_method.h"
#include "ilpo/methods/registration_helpers.h"

namespace ilpo::methods {

namespace {

OptionBinder<IlpoOptions> ilpo_keys() {
  using O = IlpoOptions;
  OptionBinder<O> keys;
  keys.add("latent_actions", &O::latent_actions,
           "|Z|, the number of latent actions; 0: the env's action count", 0, 1024)
      .add("skip_connections", &O::skip_connections,
           "conv: U-Net skips from E_p's levels into G (off: the appendix's plain bottleneck)")
      .add("state_action_layer", &O::state_action_layer,
           "mlp G: a linear FC after concatenating z's embedding and E_p(s), as in the authors' "
           "code (trains through autograd)")
      .choice("init", &O::init,
              {{"default", nets::WeightInit::Default}, {"authors", nets::WeightInit::Authors}},
              "initial weights of every ILPO network: default (LibTorch's) or authors (the "
              "authors' code: Glorot-uniform FC weights, N(0, 0.02) conv filters, zero biases)")
      .add("epochs", &O::step1_epochs,
           "epochs of step 1 over the demonstrations (paper: 1000; its code: 100)", 1, 100000)
      .add("batch_size", &O::step1_batch_size, "step-1 minibatch size", 1, 1e6)
      .add(
          "lr", [](O& o) -> double& { return o.step1_adam.lr; }, "step-1 Adam learning rate", 0, 1)
      .add(
          "beta1", [](O& o) -> double& { return o.step1_adam.beta1; }, "step-1 Adam beta1", 0,
          0.999999)
      .add("normalize", &O::normalize,
           "standardise states and deltas by the dataset's statistics in step 1")
      .add("step1_restarts", &O::step1_restarts,
           "train step 1 this many times from different initial weights and keep the model with "
           "the lowest validation L_min + L_exp (catches a latent policy collapsed onto one "
           "latent)",
           1, 100)
      .add("step1_checkpoint", &O::step1_checkpoint,
           "reuse this step-1 checkpoint instead of training step 1")
      .add("share_step1", &O::share_step1,
           "train step 1 once (first seed) and reuse it for every seed's step 2")
      .add("remap_batch_size", &O::step2_batch_size,
           "step-2 minibatch size (updates start once the buffer holds one)", 1, 1e6)
      .add(
          "remap_lr", [](O& o) -> double& { return o.step2_adam.lr; }, "step-2 Adam learning rate",
          0, 1)
      .add("epsilon", &O::epsilon, "probability of a random action while learning online", 0, 1)
      .add("remap_importance_weights", &O::remap_importance_weights,
           "step 2: weight each remap row by 1 / P(its action under the epsilon-greedy policy), "
           "so the remap learns which action yields a latent, not which one the greedy policy "
           "repeats")
      .add("outcome_memory", &O::outcome_memory,
           "step 2: remember how well each tried action's outcome fitted the latent policy at the "
           "states visited, take a known action that fitted as well as a typical demonstration, "
           "else try an untried one (the remap decides elsewhere)")
      .add("remap_fitting_rows", &O::remap_fitting_rows,
           "step 2 with ilpo.outcome_memory: the remap learns only from transitions whose outcome "
           "fitted the latent policy as well as a typical demonstration")
      .add("reset_on_misfit", &O::reset_on_misfit,
           "step 2 with ilpo.outcome_memory: end the training episode after a transition that did "
           "not fit the latent policy at a state with actions still untried (resets are free)")
      .choice("act", &O::act,
              {{"argmax_latent", LatentActing::ArgmaxLatent}, {"marginal", LatentActing::Marginal}},
              "greedy action: argmax_latent (the remap's best action for the likeliest latent) or "
              "marginal (the best action of sum_z pi(z|s) remap(a|z,s))")
      .choice("label_distance", &O::label_distance,
              {{"auto", LabelDistance::Auto},
               {"state", LabelDistance::State},
               {"embedding", LabelDistance::Embedding}},
              "closest-latent labelling: distance in state or E_p space (auto: E_p for images)");
  return keys;
}

void validate_config(const std::any& any, const ConfigContext& context) {
  validate_options_and_observations<IlpoOptions>("ilpo")(any, context);
  const auto& o = options_as<IlpoOptions>(any);
  // Generation collects whole episodes until it has at least `steps` transitions, so it holds
  // fewer than steps + one episode (the validation episodes drawn from them); a dataset file is
  // counted when the run loads it (check_training_set).
  const int64_t most = context.generated_steps + std::max(context.spec.max_episode_steps - 1, 0);
  if (context.generates_demonstrations && o.step1_batch_size > most)
    throw InputError(
        "ilpo.batch_size: " + std::to_string(o.step1_batch_size) + " is more than the at most " +
        std::to_string(most) + " transitions that demos.generate.steps " +
        std::to_string(context.generated_steps) + " generates on " + context.spec.name);
  if (o.outcome_memory && context.validation_fraction <= 0.0)
    throw InputError(
        "ilpo.outcome_memory: needs validation demonstrations to set its thresholds, and "
        "demos.validation_fraction is 0");
}

void check_training_set(const std::any& any, int64_t training, bool streamed) {
  const auto& o = options_as<IlpoOptions>(any);
  if (!streamed && training < o.step1_batch_size)
    throw InputError("ilpo.batch_size: " + std::to_string(o.step1_batch_size) +
                     " is more than the " + std::to_string(training) + " training transitions");
}

std::unique_ptr<Method> make_ilpo(const std::any& any, const MethodSetup& setup) {
  IlpoOptions options = options_as<IlpoOptions>(any);
  options.seed = setup.seed;
  const auto& demos = setup.demonstrations;
  auto ilpo = std::make_unique<IlpoMethod>(options, setup.spec, *demos.split);
  // Images: step 1 streams its minibatches from the dataset file (bounded memory).
  if (demos.streamed) ilpo->stream_step1_from(demos.dataset_dir, demos.streamed_train_episodes);
  return ilpo;
}

/// The stacked network trains mlp step 1 only, one model per seed: no restarts to choose among,
/// no layer it does not implement, nothing already trained.
bool can_train_jointly(const std::any& any, const envs::EnvSpec& spec) {
  const auto& o = options_as<IlpoOptions>(any);
  return !o.share_step1 && o.step1_restarts == 1 && !o.state_action_layer &&
         o.step1_checkpoint.empty() && o.net_kind == nets::NetKind::Mlp &&
         spec.observation_space.dtype == envs::ObsDtype::Float32;
}

std::map<uint64_t, std::string> train_jointly(const std::any& any,
                                              const JointOfflineRequest& request) {
  const ensemble::EnsembleEpochCallback on_epoch = [&](int64_t copy, const Step1EpochStats&) {
    // Once per epoch, after every copy has reported (the trainer logs the epoch itself).
    if (copy == static_cast<int64_t>(request.seeds.size()) - 1) request.after_epoch();
  };
  const auto trained = ensemble::train_step1_ensemble(
      options_as<IlpoOptions>(any), request.seeds, request.spec, request.demonstrations, on_epoch);
  std::map<uint64_t, std::string> diverged;
  for (const auto& t : trained) {
    if (!t.divergence.empty()) {
      diverged[t.seed] = t.divergence;
      continue;
    }
    ensemble::write_step1_checkpoint(t, request.seed_dir(t.seed));
    request.saved(t.seed);
  }
  return diverged;
}

}  // namespace

void register_ilpo_method(MethodRegistry& registry) {
  MethodRegistration r;
  r.name = "ilpo";
  r.description =
      "Imitating Latent Policies from Observation (Edwards et al., ICML 2019): a latent forward "
      "model and policy from states, then a remap to real actions online";
  r.demonstrations = DemonstrationUse::StatesOnly;
  r.streams_images = true;
  r.bind(ilpo_keys(), copy_common_settings<IlpoOptions>);
  r.validate = validate_config;
  r.check_training_set = check_training_set;
  r.make = make_ilpo;
  r.offline_checkpoint_file = IlpoMethod::kStep1CheckpointFile;
  r.offline_checkpoint_key = "step1_checkpoint";
  r.share_offline_key = "share_step1";
  r.check_saved_offline = [](const std::string& path) { checkpoint::load_step1(path); };
  r.can_train_offline_jointly = can_train_jointly;
  r.train_offline_jointly = train_jointly;
  r.policy_file = IlpoMethod::kStep2CheckpointFile;
  r.policy_format = checkpoint::kStep2Format;
  r.load_policy = load_ilpo_policy;
  registry.add(std::move(r));
}

}  // namespace ilpo::methods

// LAPO's registration: its config section `lapo` and its factory.

#include "ilpo/methods/lapo/lapo_checkpoint.h"
#include "ilpo/methods/lapo/lapo_method.h"
#include "ilpo/methods/registration_helpers.h"

namespace ilpo::methods {

void register_lapo_method(MethodRegistry& registry) {
  using O = LapoOptions;
  OptionBinder<O> keys;
  keys.add("hidden", &O::hidden,
           "LAPO: hidden width of the inverse/forward models and latent policy", 1, 1e6)
      .add("latent_dim", &O::latent_dim, "LAPO: size of the latent action z", 1, 1e6)
      .add("num_codebooks", &O::num_codebooks,
           "LAPO: product-quantisation codebooks z is split into (authors' code: 2)", 1, 1e6)
      .add("codebook_size", &O::codebook_size, "LAPO: entries per codebook (authors' code: 64)", 1,
           1e6)
      .add("commitment_cost", &O::commitment_cost,
           "LAPO: VQ commitment cost beta (authors' code: 0.05)", 0, 1e6)
      .add("ema", &O::ema,
           "LAPO: EMA codebook updates (authors' code) instead of the codebook loss")
      .add("ema_decay", &O::ema_decay, "LAPO: EMA decay of the codebook", 0, 1)
      .add("stage1_epochs", &O::stage1_epochs,
           "LAPO: passes of the inverse + forward model over the demonstrations", 0, 100000)
      .add("batch_size", &O::batch_size, "LAPO: minibatch of stage 1 and the latent policy", 1, 1e6)
      .add(
          "lr", [](O& o) -> double& { return o.adam.lr; },
          "LAPO: stage-1 Adam learning rate (authors' code)", 0, 1)
      .add("grad_clip", &O::grad_clip, "LAPO: stage-1 gradient-norm clip, 0: none", 0, 1e9)
      .add("policy_epochs", &O::policy_epochs, "LAPO: latent-policy passes over the demonstrations",
           0, 100000)
      .add(
          "policy_lr", [](O& o) -> double& { return o.policy_adam.lr; },
          "LAPO: latent-policy Adam learning rate", 0, 1)
      .add("quantized_latents", &O::quantized_latents,
           "LAPO: the policy regresses and the decoder reads z_q (true) or z_e (false, authors' "
           "code)")
      .add("decoder_reads_state", &O::decoder_reads_state,
           "LAPO: decoder pi(a | z, s) (true) or pi(a | z) (false, authors' code)")
      .add("decoder_batch_size", &O::decoder_batch_size, "LAPO: online decoder minibatch", 1, 1e6)
      .add(
          "decoder_lr", [](O& o) -> double& { return o.decoder_adam.lr; },
          "LAPO: online decoder Adam learning rate", 0, 1)
      .add("decoder_updates", &O::decoder_updates, "LAPO: decoder steps per interaction", 0, 1e6)
      .add("epsilon", &O::epsilon, "LAPO: probability of a random action online", 0, 1)
      .add("normalize", &O::normalize,
           "LAPO: standardise states (and the forward model's s' - s) by demonstration statistics");

  MethodRegistration r;
  r.name = "lapo";
  r.description =
      "Latent Action Policies (Schmidt and Jiang, ICLR 2024): a vector-quantised latent inverse "
      "model and forward model from states, a latent policy, then a decoder to real actions "
      "online";
  r.demonstrations = DemonstrationUse::StatesOnly;
  r.bind(keys, copy_common_settings<O>);
  r.validate = validate_options_and_observations<O>("lapo");
  r.make = make_from_demonstrations<LapoMethod, O>();
  r.policy_file = LapoMethod::kCheckpointFile;
  r.policy_format = kLapoCheckpointFormat;
  r.load_policy = load_lapo_policy;
  registry.add(std::move(r));
}

}  // namespace ilpo::methods

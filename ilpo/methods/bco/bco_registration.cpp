// BCO's registration: its config section `bco` and its factory.

#include "ilpo/methods/bco/bco_checkpoint.h"
#include "ilpo/methods/bco/bco_method.h"
#include "ilpo/methods/registration_helpers.h"

namespace ilpo::methods {

void register_bco_method(MethodRegistry& registry) {
  using O = BcoOptions;
  OptionBinder<O> keys;
  keys.add("pre_interactions", &O::pre_interactions,
           "BCO: random-action interactions before the first training (paper: |I_pre|)", 1, 1e9)
      .add("steps_per_iteration", &O::steps_per_iteration,
           "BCO: policy interactions between retrainings, alpha*|I_pre| (paper's code: 50)", 1, 1e9)
      .add("inverse_updates", &O::inverse_updates,
           "BCO: inverse-model Adam steps per retraining (paper's code: 10000)", 0, 1e9)
      .add("policy_updates", &O::policy_updates,
           "BCO: policy Adam steps per retraining (paper's code: 10000)", 0, 1e9)
      .add("batch_size", &O::batch_size, "BCO: minibatch size of both networks", 1, 1e6)
      .add(
          "lr", [](O& o) -> double& { return o.adam.lr; },
          "BCO: Adam learning rate of both networks", 0, 1)
      .add("epsilon", &O::epsilon, "BCO: probability of a random action after the random phase", 0,
           1)
      .add("normalize", &O::normalize,
           "BCO: standardise states by the demonstrations' state mean and std");

  MethodRegistration r;
  r.name = "bco";
  r.description =
      "Behavioral Cloning from Observation, BCO(alpha) (Torabi et al., IJCAI 2018): an inverse "
      "model from the agent's own interactions labels the demonstrations";
  r.demonstrations = DemonstrationUse::StatesOnly;
  r.bind(keys, copy_common_settings<O>);
  r.validate = validate_options_and_observations<O>("bco");
  r.make = make_from_demonstrations<BcoMethod, O>();
  r.policy_file = BcoMethod::kCheckpointFile;
  r.policy_format = kBcoCheckpointFormat;
  r.load_policy = load_bco_policy;
  registry.add(std::move(r));
}

}  // namespace ilpo::methods

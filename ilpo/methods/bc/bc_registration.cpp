// Behavioral Cloning's registration: its config section `bc` and its factory.

#include "ilpo/methods/bc/bc_checkpoint.h"
#include "ilpo/methods/bc/bc_method.h"
#include "ilpo/methods/registration_helpers.h"

namespace ilpo::methods {

void register_bc_method(MethodRegistry& registry) {
  using O = BcOptions;
  OptionBinder<O> keys;
  keys.add("epochs", &O::epochs, "BC: passes over the demonstrations' (s, a) pairs (networks: net)",
           0, 100000)
      .add("batch_size", &O::batch_size, "BC: minibatch size", 1, 1e6)
      .add(
          "lr", [](O& o) -> double& { return o.adam.lr; },
          "BC: Adam learning rate (beta1 0.5, as ILPO's step 1)", 0, 1)
      .add("normalize", &O::normalize,
           "BC: standardise states by the demonstrations' mean and std");

  MethodRegistration r;
  r.name = "bc";
  r.description = "Behavioral Cloning: a classifier of the demonstrations' actions (sees actions)";
  r.demonstrations = DemonstrationUse::StatesAndActions;
  r.bind(keys, copy_common_settings<O>);
  r.validate = validate_options_and_observations<O>("bc");
  r.make = make_from_demonstrations<BcMethod, O>();
  r.policy_file = BcMethod::kCheckpointFile;
  r.policy_format = kBcCheckpointFormat;
  r.load_policy = load_bc_policy;
  registry.add(std::move(r));
}

}  // namespace ilpo::methods

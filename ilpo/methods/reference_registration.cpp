// The reference methods' registrations: `random` and `expert`, without options.

#include "ilpo/methods/method_registry.h"
#include "ilpo/methods/reference_methods.h"

namespace ilpo::methods {

void register_reference_methods(MethodRegistry& registry) {
  MethodRegistration random;
  random.name = "random";
  random.description = "uniformly random actions (the score's 0)";
  random.make = [](const std::any&, const MethodSetup& setup) -> std::unique_ptr<Method> {
    return std::make_unique<RandomMethod>(setup.spec.num_actions, setup.seed);
  };
  registry.add(std::move(random));

  MethodRegistration expert;
  expert.name = "expert";
  expert.description = "the expert demos.generate.expert names (the score's 1)";
  expert.acts_as_expert = true;
  expert.make = [](const std::any&, const MethodSetup& setup) -> std::unique_ptr<Method> {
    return std::make_unique<ExpertMethod>(setup.expert, setup.spec);
  };
  registry.add(std::move(expert));
}

}  // namespace ilpo::methods

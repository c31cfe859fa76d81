// The lookahead method's registration: its config section `lookahead` bound to LookaheadOptions,
// its checks and its factory (ilpo/methods/method_registry.h; docs/extending.md).

#include <memory>
#include <string>

#include "base/input_error.h"
#include "ilpo/methods/method_registry.h"
#include "lookahead_method.h"
#include "plugins.h"

namespace line_walk {

namespace m = ilpo::methods;

void register_lookahead_method(m::MethodRegistry& registry) {
  using O = LookaheadOptions;
  m::OptionBinder<O> keys;
  keys.add("neighbours", &O::neighbours,
           "lookahead: demonstrated states whose successors' mean is the target", 1, 1000)
      .choice("distance", &O::distance,
              {{"euclidean", Distance::Euclidean}, {"manhattan", Distance::Manhattan}},
              "lookahead: distance between states");

  m::MethodRegistration r;
  r.name = "lookahead";
  r.description =
      "greedy one-step lookahead towards demonstrated successor states (states only; clones the "
      "env)";
  r.demonstrations = m::DemonstrationUse::StatesOnly;
  // The top-level net, threads and device do not concern it.
  r.bind(keys, [](O&, const m::CommonSettings&) {});
  r.validate = [](const std::any&, const m::ConfigContext& context) {
    if (context.spec.observation_space.dtype != ilpo::envs::ObsDtype::Float32)
      throw ilpo::InputError("method lookahead: " + context.spec.name +
                             " observes images; lookahead compares float vectors");
  };
  r.check_training_set = [](const std::any& any, int64_t training_transitions, bool) {
    const O& options = m::options_as<O>(any);
    if (training_transitions < options.neighbours)
      throw ilpo::InputError("lookahead.neighbours: " + std::to_string(options.neighbours) +
                             " is more than the " + std::to_string(training_transitions) +
                             " training transitions");
  };
  r.make = [](const std::any& any, const m::MethodSetup& setup) -> std::unique_ptr<m::Method> {
    return std::make_unique<LookaheadMethod>(m::options_as<O>(any), setup.spec,
                                             training_transitions(*setup.demonstrations.split));
  };
  registry.add(std::move(r));
}

}  // namespace line_walk

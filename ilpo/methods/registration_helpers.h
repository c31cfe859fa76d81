#pragma once
/// Pieces most registrations share (MethodRegistration, method_registry.h): for option structs
/// with the usual `net_kind`, `threads`, `device`, `normalize` and `seed` fields, and methods
/// built as M(Options, EnvSpec, TransitionSplit). Included by registration files only (it
/// brings in LibTorch through the demonstrations' tensors).

#include <memory>
#include <string>

#include "ilpo/data/transitions.h"
#include "ilpo/methods/method_registry.h"
#include "ilpo/methods/observation_fit.h"

namespace ilpo::methods {

/// Copies the config's top-level net, threads and device into the struct (bind's `common`).
template <class Options>
void copy_common_settings(Options& options, const CommonSettings& common) {
  options.net_kind = common.net_kind;
  options.threads = common.threads;
  options.device = common.device;
}

/// A `validate` that runs the struct's own validate(Options) and checks that its network kind
/// reads the environment's observations.
template <class Options>
auto validate_options_and_observations(std::string section) {
  return [section](const std::any& any, const ConfigContext& context) {
    const auto& options = options_as<Options>(any);
    validate(options);
    check_observation_fit(section, options.net_kind, options.normalize, context.spec);
  };
}

/// A `make` that builds M(options with the seed, spec, demonstrations).
template <class M, class Options>
auto make_from_demonstrations() {
  return [](const std::any& any, const MethodSetup& setup) -> std::unique_ptr<Method> {
    Options options = options_as<Options>(any);
    options.seed = setup.seed;
    return std::make_unique<M>(options, setup.spec, *setup.demonstrations.split);
  };
}

}  // namespace ilpo::methods

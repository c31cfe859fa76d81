#include "experiments/runner/method_factory.h"

namespace ilpo::runner {

std::unique_ptr<methods::Method> make_method(const config::ExperimentConfig& config,
                                             const envs::EnvSpec& spec,
                                             const RunDemonstrations& demos, uint64_t seed) {
  methods::MethodDemonstrations given;
  if (config.uses_demonstrations()) given.split = &demos.split;
  given.dataset_dir = demos.dataset_dir;
  given.streamed = demos.streamed;
  given.streamed_train_episodes = demos.streamed_train_episodes;
  return config.registration->make(config.method_options, {spec, given, seed, config.demos.expert});
}

}  // namespace ilpo::runner

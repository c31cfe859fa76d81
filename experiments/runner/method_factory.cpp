#include "experiments/runner/method_factory.h"

#include <filesystem>

#include "envs/input_error.h"
#include "envs/random.h"
#include "experiments/runner/run_demonstrations.h"
#include "ilpo/methods/bc/bc_method.h"
#include "ilpo/methods/bco/bco_method.h"
#include "ilpo/methods/ilpo/ilpo_method.h"
#include "ilpo/methods/reference_methods.h"

namespace ilpo::runner {

bool method_uses_demonstrations(const std::string& method) {
  return method == "ilpo" || method == "bc" || method == "bco";
}

std::unique_ptr<methods::Method> make_method(const config::ExperimentConfig& config,
                                             const envs::EnvSpec& spec,
                                             const RunDemonstrations& demos, uint64_t seed,
                                             const std::string& run_dir) {
  if (config.method == "random")
    return std::make_unique<methods::RandomMethod>(spec.num_actions, seed);
  if (config.method == "expert")
    return std::make_unique<methods::ExpertMethod>(config.demos.expert, spec);
  if (config.method == "ilpo") {
    methods::IlpoOptions options = config.ilpo;
    options.seed = seed;
    if (config.share_step1 && options.step1_checkpoint.empty() && seed != config.seeds.front()) {
      // Reuse the first seed's step 1 (saved by its run) for every later seed's step 2.
      const auto first = std::filesystem::path(run_dir).parent_path() /
                         ("seed_" + std::to_string(config.seeds.front())) /
                         methods::IlpoMethod::kStep1CheckpointFile;
      options.step1_checkpoint = first.string();
    }
    auto ilpo = std::make_unique<methods::IlpoMethod>(options, spec, demos.split);
    // Images: step 1 streams its minibatches from the dataset file (bounded memory).
    if (demos.streamed) ilpo->stream_step1_from(demos.dataset_dir, demos.streamed_train_episodes);
    return ilpo;
  }
  if (config.method == "bc") {
    methods::BcOptions options = config.bc;
    options.seed = seed;
    return std::make_unique<methods::BcMethod>(options, spec, demos.split);
  }
  if (config.method == "bco") {
    methods::BcoOptions options = config.bco;
    options.seed = seed;
    return std::make_unique<methods::BcoMethod>(options, spec, demos.split);
  }
  throw InputError("unknown method '" + config.method + "'");
}

}  // namespace ilpo::runner

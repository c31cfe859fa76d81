#include "experiments/sweep/shared_demonstrations.h"

#include <filesystem>
#include <set>

#include "experiments/runner/demo_cache.h"
#include "experiments/runner/method_factory.h"

namespace ilpo::sweep {

size_t prepare_demonstrations(const std::vector<config::ExperimentConfig>& configs) {
  std::set<std::string> done;
  for (const auto& config : configs) {
    if (!config.uses_demonstrations()) continue;
    const std::string key = config.demos.path.empty()
                                ? (std::filesystem::path(config.demos.cache_dir) /
                                   runner::demo_cache_name(config.env, config.demos))
                                      .string()
                                : config.demos.path;
    if (done.insert(key).second) runner::resolve_demonstrations(config);
  }
  return done.size();
}

}  // namespace ilpo::sweep

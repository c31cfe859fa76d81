#include "experiments/runner/joint_offline_stage.h"

#include <algorithm>
#include <chrono>
#include <filesystem>

#include <spdlog/spdlog.h>

#include "base/input_error.h"
#include "experiments/runner/interrupt.h"
#include "ilpo/common/device.h"

namespace ilpo::runner {

std::vector<uint64_t> joint_offline_seeds(const config::ExperimentConfig& config,
                                          const envs::EnvSpec& spec,
                                          const std::vector<uint64_t>& skip) {
  // On the CPU the hand-written step-1 pass trains one seed after another faster than the
  // stacked network trains them together (docs/performance.md), so "auto" stacks elsewhere only.
  const bool wanted =
      config.ensemble == "true" ||
      (config.ensemble == "auto" && !common::resolve_device(config.common.device).is_cpu());
  const methods::MethodRegistration& method = *config.registration;
  if (!wanted || !method.can_train_offline_jointly ||
      !method.can_train_offline_jointly(config.method_options, spec))
    return {};
  std::vector<uint64_t> seeds;
  for (uint64_t seed : config.seeds)
    if (std::find(skip.begin(), skip.end(), seed) == skip.end()) seeds.push_back(seed);
  if (seeds.size() < 2) return {};
  return seeds;
}

std::map<uint64_t, std::string> train_joint_offline_stage(
    const config::ExperimentConfig& config, const envs::EnvSpec& spec,
    const data::TransitionSplit& demos, const std::vector<uint64_t>& seeds,
    const std::function<std::string(uint64_t)>& seed_dir,
    const std::function<void(uint64_t)>& saved) {
  // The seeds' directories appear when their work starts, as for a seed trained alone.
  for (uint64_t seed : seeds) {
    const std::string dir = seed_dir(seed);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw InputError(dir + ": cannot create: " + ec.message());
  }
  spdlog::info("{} offline phase: {} seeds trained as one ensemble", config.method, seeds.size());
  const auto start = std::chrono::steady_clock::now();
  const auto diverged = config.registration->train_offline_jointly(
      config.method_options, {spec, demos, seeds, seed_dir, saved, [] { throw_if_interrupted(); }});
  spdlog::info("{} offline phase: ensemble of {} seeds done in {:.1f} s", config.method,
               seeds.size(),
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return diverged;
}

}  // namespace ilpo::runner

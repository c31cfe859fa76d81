#include "experiments/runner/step1_ensemble_stage.h"

#include <algorithm>
#include <chrono>
#include <filesystem>

#include <spdlog/spdlog.h>

#include "envs/input_error.h"
#include "experiments/runner/interrupt.h"
#include "ilpo/common/device.h"
#include "ilpo/ensemble/train_step1_ensemble.h"

namespace ilpo::runner {

std::vector<uint64_t> step1_ensemble_seeds(const config::ExperimentConfig& config,
                                           const envs::EnvSpec& spec,
                                           const std::vector<uint64_t>& skip) {
  // On the CPU the hand-written step-1 pass trains one seed after another faster than the
  // stacked network trains them together (docs/performance.md), so "auto" stacks elsewhere only.
  const bool wanted =
      config.ensemble == "true" ||
      (config.ensemble == "auto" && !common::resolve_device(config.device).is_cpu());
  // Restarts choose among several models per seed, which the ensemble does not train.
  if (!wanted || config.method != "ilpo" || config.share_step1 || config.ilpo.step1_restarts > 1 ||
      config.ilpo.state_action_layer || !config.ilpo.step1_checkpoint.empty() ||
      config.ilpo.net_kind != nets::NetKind::Mlp ||
      spec.observation_space.dtype != envs::ObsDtype::Float32)
    return {};
  std::vector<uint64_t> seeds;
  for (uint64_t seed : config.seeds)
    if (std::find(skip.begin(), skip.end(), seed) == skip.end()) seeds.push_back(seed);
  if (seeds.size() < 2) return {};
  return seeds;
}

std::map<uint64_t, std::string> train_step1_ensemble_stage(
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
  spdlog::info("ilpo step 1: {} seeds trained as one ensemble ({} epochs)", seeds.size(),
               config.ilpo.step1_epochs);
  const auto start = std::chrono::steady_clock::now();
  const auto last = static_cast<int64_t>(seeds.size()) - 1;
  const ensemble::EnsembleEpochCallback on_epoch = [&](int64_t copy,
                                                       const methods::Step1EpochStats& stats) {
    // Once per epoch, after every copy has reported (the trainer logs the epoch itself).
    if (copy == last) throw_if_interrupted();
  };
  const auto trained = ensemble::train_step1_ensemble(config.ilpo, seeds, spec, demos, on_epoch);
  std::map<uint64_t, std::string> diverged;
  for (const auto& t : trained) {
    if (!t.divergence.empty()) {
      diverged[t.seed] = t.divergence;
      continue;
    }
    ensemble::write_step1_checkpoint(t, seed_dir(t.seed));
    saved(t.seed);
  }
  spdlog::info("ilpo step 1: ensemble of {} seeds done in {:.1f} s", seeds.size(),
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return diverged;
}

}  // namespace ilpo::runner

#pragma once
/// The runner's use of the step-1 ensemble: before the seeds run one by one, ILPO's step 1 of
/// every seed that still needs it is trained at once as one batched network
/// (ilpo/ensemble), and each seed's model is written as its seed_S/ilpo_step1.pt. Each seed's run
/// then loads that file exactly as it loads the step 1 of an interrupted earlier run, so the
/// rest of the runner (step 2, evaluation, curves, resume) is the same with or without it.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "envs/env_spec.h"
#include "experiments/config/experiment_config.h"
#include "ilpo/data/transitions.h"

namespace ilpo::runner {

/// The seeds whose step 1 the ensemble trains: those of `config` not in `skip` (finished, or with
/// a step 1 already saved), when the config asks for it (`ensemble`, method ilpo, mlp networks,
/// vector observations, no ilpo.step1_checkpoint, no ilpo.share_step1, one step-1 restart, no
/// state_action_layer) and at least two are left.
/// Empty otherwise: one seed gains nothing from batching.
std::vector<uint64_t> step1_ensemble_seeds(const config::ExperimentConfig& config,
                                           const envs::EnvSpec& spec,
                                           const std::vector<uint64_t>& skip);

/// Trains step 1 of `seeds` as one ensemble and writes each seed's checkpoint to
/// `seed_dir(seed)`/ilpo_step1.pt, calling `saved(seed)` after each. Returns, for the seeds whose
/// losses went non-finite (no checkpoint written), the reason. Checks for an interrupt after
/// every epoch (runner::Interrupted).
std::map<uint64_t, std::string> train_step1_ensemble_stage(
    const config::ExperimentConfig& config, const envs::EnvSpec& spec,
    const data::TransitionSplit& demos, const std::vector<uint64_t>& seeds,
    const std::function<std::string(uint64_t)>& seed_dir,
    const std::function<void(uint64_t)>& saved);

}  // namespace ilpo::runner

#pragma once
/// The runner's use of joint offline training (config key `ensemble`): before the seeds run one
/// by one, the offline phase of every seed that still needs it is trained at once, for methods
/// whose registration can (ILPO's step 1 as one batched network, ilpo/ensemble), and each seed's
/// result is written as its seed_S/OFFLINE_FILE. Each seed's run then loads that file exactly
/// as it loads the offline phase of an interrupted earlier run, so the rest of the runner (online
/// phase, evaluation, curves, resume) is the same with or without it.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "envs/env_spec.h"
#include "experiments/config/experiment_config.h"

namespace ilpo::data {
struct TransitionSplit;
}

namespace ilpo::runner {

/// The seeds whose offline phase is trained jointly: those of `config` not in `skip` (finished,
/// or with an offline phase already saved), when `ensemble` asks for it and the method's
/// registration can train these options jointly, and at least two are left. Empty otherwise:
/// one seed gains nothing from batching.
std::vector<uint64_t> joint_offline_seeds(const config::ExperimentConfig& config,
                                          const envs::EnvSpec& spec,
                                          const std::vector<uint64_t>& skip);

/// Trains the offline phase of `seeds` jointly and writes each seed's file into
/// `seed_dir(seed)`, calling `saved(seed)` after each. Returns, for the seeds whose training
/// diverged (nothing written), the reason. Checks for an interrupt after every epoch
/// (runner::Interrupted).
std::map<uint64_t, std::string> train_joint_offline_stage(
    const config::ExperimentConfig& config, const envs::EnvSpec& spec,
    const data::TransitionSplit& demos, const std::vector<uint64_t>& seeds,
    const std::function<std::string(uint64_t)>& seed_dir,
    const std::function<void(uint64_t)>& saved);

}  // namespace ilpo::runner

#pragma once
/// The returns a run's score is set between: uniformly random actions and the env's expert, each
/// over 100 episodes from a fixed seed under the run's evaluation protocol. They depend only on
/// the env (name and params), the expert's name and the protocol (schedule.eval_epsilon,
/// eval_max_steps), so a process computes each once: a sweep computes its runs' before forking
/// them (experiments/sweep/child_process.h), and every run finds them here instead of spending
/// 0.2-0.5 s (MountainCar's 200-step episodes) on them again.

#include <optional>

#include "experiments/config/experiment_config.h"

namespace ilpo::runner {

/// R_random under `config`'s env and evaluation protocol, remembered.
double random_reference_return(const config::ExperimentConfig& config);

/// R_expert of config.demos.expert under `config`'s env and protocol, remembered; nothing when
/// the env has no expert of that name.
std::optional<double> expert_reference_return(const config::ExperimentConfig& config);

/// Computes what a run of `config` will ask for (the expert's return only where the dataset's
/// clean expert return cannot stand in for it), so that forked runs inherit it.
void preload_reference_returns(const config::ExperimentConfig& config);

/// How many reference evaluations this process has run (each computed value counts once).
int reference_evaluations_run();

}  // namespace ilpo::runner

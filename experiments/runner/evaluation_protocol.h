#pragma once
/// How a run evaluates a policy: schedule.eval_epsilon's random actions and eval_max_steps'
/// episode cap around eval::evaluate_greedy's batched episodes.

#include <cstdint>

#include "experiments/config/experiment_config.h"
#include "ilpo/eval/greedy_eval.h"

namespace ilpo::runner {

/// The evaluation protocol of `schedule`: `episodes` copies from `seed`, and the random actions
/// (drawn from `random_actions_seed`) and step cap of schedule.eval_epsilon / eval_max_steps.
eval::GreedyEvalOptions evaluation_options(const config::ScheduleConfig& schedule, int episodes,
                                           uint64_t seed, uint64_t random_actions_seed);

/// schedule.greedy_eval_episodes' second protocol: `episodes` copies from `seed`, no random
/// actions, the env's own limit.
eval::GreedyEvalOptions greedy_evaluation_options(int episodes, uint64_t seed);

/// No random actions and no cap below the env's own: the protocol a dataset's clean expert
/// return was measured under.
bool greedy_protocol(const config::ScheduleConfig& schedule);

}  // namespace ilpo::runner

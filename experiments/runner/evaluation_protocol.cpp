#include "experiments/runner/evaluation_protocol.h"

namespace ilpo::runner {

eval::GreedyEvalOptions evaluation_options(const config::ScheduleConfig& schedule, int episodes,
                                           uint64_t seed, uint64_t random_actions_seed) {
  eval::GreedyEvalOptions o;
  o.episodes = episodes;
  o.seed = seed;
  o.num_threads = 1;
  o.epsilon = schedule.eval_epsilon;
  o.epsilon_seed = random_actions_seed;
  o.max_steps = static_cast<int>(schedule.eval_max_steps);
  return o;
}

eval::GreedyEvalOptions greedy_evaluation_options(int episodes, uint64_t seed) {
  config::ScheduleConfig greedy;  // eval_epsilon 0, eval_max_steps 0
  return evaluation_options(greedy, episodes, seed, 0);
}

bool greedy_protocol(const config::ScheduleConfig& schedule) {
  return schedule.eval_epsilon == 0.0 && schedule.eval_max_steps == 0;
}

}  // namespace ilpo::runner

#include "ilpo/methods/reference_methods.h"

#include <cstring>

namespace ilpo::methods {

void RandomMethod::act_greedy(envs::VectorEnv& envs, std::vector<int>& actions) {
  actions.resize(envs.size());
  for (auto& a : actions) a = rng_.uniform_int(num_actions_);
}

envs::Expert& ExpertMethod::expert_for(size_t copy, const envs::Env& env) {
  while (experts_.size() <= copy) experts_.push_back(envs::make_expert(expert_name_, spec_));
  envs::Expert& expert = *experts_[copy];
  if (env.elapsed_steps() == 0) expert.begin_episode();  // a fresh episode, after (auto-)reset
  return expert;
}

int ExpertMethod::act_online(const envs::Env& env, const envs::Observation& observation) {
  return expert_for(0, env).act(env, observation);
}

void ExpertMethod::act_greedy(envs::VectorEnv& envs, std::vector<int>& actions) {
  actions.resize(envs.size());
  const int64_t size = envs.spec().observation_space.size();
  envs::Observation one;
  for (int i = 0; i < envs.size(); ++i) {
    const envs::Observation& batch = envs.observations();
    if (!batch.values.empty())
      one.values.assign(batch.values.begin() + i * size, batch.values.begin() + (i + 1) * size);
    else
      one.pixels.assign(batch.pixels.begin() + i * size, batch.pixels.begin() + (i + 1) * size);
    // Copy 0 of the evaluation envs gets its own expert, separate from act_online's.
    actions[i] = expert_for(static_cast<size_t>(i) + 1, envs.env(i)).act(envs.env(i), one);
  }
}

}  // namespace ilpo::methods

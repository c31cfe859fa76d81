#pragma once
// Demonstrations for the core tests, made here rather than read from a dataset so the tests
// depend on nothing but envs/: CartPole-v1 under the scripted controller
// a = 1 if 3*theta + theta_dot > 0, with a fraction of uniformly random actions.

#include <cstdint>
#include <vector>

#include <torch/torch.h>

#include "envs/random.h"
#include "envs/registry.h"
#include "ilpo/data/transitions.h"

namespace ilpo::test {

inline data::Transitions cartpole_demos(int64_t transitions, double noise, uint64_t seed) {
  auto env = envs::make_env("CartPole-v1");
  envs::Rng rng(seed ^ 0x5eedULL);
  std::vector<float> s, s2;
  std::vector<int64_t> a;
  std::vector<float> r;
  envs::Observation obs = env->reset(seed);
  envs::StepResult result;
  uint64_t episode = 0;
  while (static_cast<int64_t>(a.size()) < transitions) {
    const auto& v = obs.values;
    int action = 3.0f * v[2] + v[3] > 0.0f ? 1 : 0;
    if (rng.bernoulli(noise)) action = rng.uniform_int(2);
    env->step(action, result);
    s.insert(s.end(), v.begin(), v.end());
    s2.insert(s2.end(), result.observation.values.begin(), result.observation.values.end());
    a.push_back(action);
    r.push_back(static_cast<float>(result.reward));
    if (result.terminated || result.truncated)
      obs = env->reset(seed + 1000003ULL * ++episode);
    else
      obs = result.observation;
  }
  const int64_t n = static_cast<int64_t>(a.size());
  data::Transitions t;
  t.states = torch::from_blob(s.data(), {n, 4}, torch::kFloat32).clone();
  t.next_states = torch::from_blob(s2.data(), {n, 4}, torch::kFloat32).clone();
  t.actions = torch::from_blob(a.data(), {n}, torch::kInt64).clone();
  t.rewards = torch::from_blob(r.data(), {n}, torch::kFloat32).clone();
  return t;
}

}  // namespace ilpo::test

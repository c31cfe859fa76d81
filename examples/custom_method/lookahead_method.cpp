#include "lookahead_method.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "envs/vector_env.h"

namespace line_walk {

LookaheadMethod::LookaheadMethod(LookaheadOptions options, const ilpo::envs::EnvSpec& spec,
                                 DemonstratedTransitions demonstrations)
    : options_(options),
      num_actions_(spec.num_actions),
      demonstrations_(std::move(demonstrations)) {
  if (demonstrations_.dims != spec.observation_space.size())
    throw std::logic_error("lookahead: the demonstrations' states do not match " + spec.name);
  if (demonstrations_.size() < options_.neighbours)
    throw std::logic_error("lookahead: fewer demonstrated transitions than neighbours");
}

double LookaheadMethod::distance(const float* a, const float* b) const {
  double sum = 0.0;
  for (int64_t d = 0; d < demonstrations_.dims; ++d) {
    const double diff = static_cast<double>(a[d]) - static_cast<double>(b[d]);
    sum += options_.distance == Distance::Euclidean ? diff * diff : std::abs(diff);
  }
  return options_.distance == Distance::Euclidean ? std::sqrt(sum) : sum;
}

int LookaheadMethod::act(const ilpo::envs::Env& env, const std::vector<float>& observation) const {
  const int64_t dims = demonstrations_.dims;
  const int64_t n = demonstrations_.size();
  const int64_t k = options_.neighbours;

  // The k demonstrated states nearest to the observation (ties: the earlier transition).
  std::vector<std::pair<double, int64_t>> nearest(n);
  for (int64_t i = 0; i < n; ++i)
    nearest[i] = {distance(observation.data(), &demonstrations_.states[i * dims]), i};
  std::partial_sort(nearest.begin(), nearest.begin() + k, nearest.end());

  // Their successors' mean is where the demonstrator went from states like this one.
  std::vector<float> target(dims, 0.0f);
  for (int64_t j = 0; j < k; ++j)
    for (int64_t d = 0; d < dims; ++d)
      target[d] += demonstrations_.next_states[nearest[j].second * dims + d] / k;

  int best = 0;
  double best_distance = std::numeric_limits<double>::infinity();
  ilpo::envs::StepResult outcome;
  for (int action = 0; action < num_actions_; ++action) {
    auto copy = env.clone();
    copy->step(action, outcome);
    const double d = distance(outcome.observation.values.data(), target.data());
    if (d < best_distance) {
      best = action;
      best_distance = d;
    }
  }
  return best;
}

int LookaheadMethod::act_online(const ilpo::envs::Env& env,
                                const ilpo::envs::Observation& observation) {
  return act(env, observation.values);
}

void LookaheadMethod::act_greedy(ilpo::envs::VectorEnv& envs, std::vector<int>& actions) {
  actions.resize(envs.size());
  const int64_t dims = demonstrations_.dims;
  const auto& batch = envs.observations().values;
  std::vector<float> one(dims);
  for (int i = 0; i < envs.size(); ++i) {
    std::copy(batch.begin() + i * dims, batch.begin() + (i + 1) * dims, one.begin());
    actions[i] = act(envs.env(i), one);
  }
}

std::vector<ilpo::methods::Metric> LookaheadMethod::metrics() const {
  return {{"demonstrated_transitions", static_cast<double>(demonstrations_.size())}};
}

}  // namespace line_walk

#include "envs/env.h"

#include <stdexcept>

namespace ilpo::envs {

void Env::reset(std::optional<uint64_t> seed_value, Observation& observation) {
  if (seed_value) seed(*seed_value);
  reset_state();
  elapsed_steps_ = 0;
  episode_over_ = false;
  observe(observation);
}

Observation Env::reset(std::optional<uint64_t> seed_value) {
  Observation observation;
  reset(seed_value, observation);
  return observation;
}

void Env::step(int action, StepResult& result) {
  if (episode_over_) throw std::logic_error(spec().name + ": step() called before reset()");
  if (action < 0 || action >= spec().num_actions)
    throw std::out_of_range(spec().name + ": action " + std::to_string(action) + " outside [0, " +
                            std::to_string(spec().num_actions) + ")");
  result.reward = 0.0;
  result.terminated = false;
  step_dynamics(action, result);
  ++elapsed_steps_;
  // Gymnasium's TimeLimit wrapper; a terminating step is reported as terminated only.
  result.truncated = !result.terminated && elapsed_steps_ >= spec().max_episode_steps;
  episode_over_ = result.terminated || result.truncated;
  observe(result.observation);
}

StepResult Env::step(int action) {
  StepResult result;
  step(action, result);
  return result;
}

std::vector<double> Env::state_vector() const {
  throw std::logic_error(spec().name + " has no flat state vector");
}

void Env::load_state_vector(const std::vector<double>&) {
  throw std::logic_error(spec().name + " has no flat state vector");
}

void Env::set_state_vector(const std::vector<double>& state, int elapsed_steps) {
  load_state_vector(state);
  elapsed_steps_ = elapsed_steps;
  episode_over_ = false;
}

}  // namespace ilpo::envs

#include "line_walk_env.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "base/input_error.h"

namespace line_walk {

LineWalkEnv::LineWalkEnv(double step_size, int max_episode_steps) : step_size_(step_size) {
  spec_.name = kName;
  spec_.observation_space = {ilpo::envs::ObsDtype::Float32, {1}, {-1.0f}, {1.0f}};
  spec_.num_actions = 2;
  spec_.max_episode_steps = max_episode_steps;
  // Starting at -0.45 on average, the straight walk to +1 takes about 15 steps at 0.1.
  spec_.reward_threshold = -20.0;
}

void LineWalkEnv::reset_state() {
  position_ = rng_.uniform(-0.9, 0.0);
}

void LineWalkEnv::step_dynamics(int action, ilpo::envs::StepResult& result) {
  if (action != 0 && action != 1)
    throw std::invalid_argument(std::string(kName) + ": action " + std::to_string(action) +
                                " is not 0 or 1");
  position_ = std::min(1.0, std::max(-1.0, position_ + (action == 1 ? step_size_ : -step_size_)));
  result.reward = -1.0;
  result.terminated = position_ >= 1.0;
}

void LineWalkEnv::observe(ilpo::envs::Observation& observation) const {
  observation.values.assign(1, static_cast<float>(position_));
}

std::unique_ptr<ilpo::envs::Env> LineWalkEnv::clone() const {
  return std::make_unique<LineWalkEnv>(*this);
}

void LineWalkEnv::load_state_vector(const std::vector<double>& state) {
  if (state.size() != 1)
    throw std::invalid_argument(std::string(kName) + ": the state vector is one position");
  position_ = state[0];
}

void register_line_walk(ilpo::envs::EnvRegistry& registry) {
  registry.add({LineWalkEnv::kName,
                "a point walking left or right on [-1, 1] to reach +1; -1 per step",
                {{"step_size", "0.1", "distance of one step (0 .. 1]"}},
                [](const ilpo::envs::ParamReader& params) {
                  const double step_size = params.get_double("step_size");
                  if (!(step_size > 0.0 && step_size <= 1.0))
                    throw ilpo::InputError(std::string(LineWalkEnv::kName) + ": step_size " +
                                           std::to_string(step_size) + " is not in (0, 1]");
                  return std::make_unique<LineWalkEnv>(
                      step_size,
                      ilpo::envs::resolve_time_limit(params, LineWalkEnv::kDefaultTimeLimit));
                }});
}

}  // namespace line_walk

#include "envs/classic/mountain_car.h"

#include <algorithm>
#include <cmath>

namespace ilpo::envs {

MountainCar::MountainCar(int max_episode_steps)
    : ClassicControlEnv([&] {
        EnvSpec spec;
        spec.name = "MountainCar-v0";
        spec.observation_space = {
            ObsDtype::Float32,
            {2},
            {static_cast<float>(kMinPosition), static_cast<float>(-kMaxSpeed)},
            {static_cast<float>(kMaxPosition), static_cast<float>(kMaxSpeed)}};
        spec.num_actions = 3;
        spec.max_episode_steps = max_episode_steps;
        spec.reward_threshold = -110.0;
        return spec;
      }()) {}

void MountainCar::reset_state() {
  state_ = {rng_.uniform(-0.6, -0.4), 0.0};
}

void MountainCar::step_dynamics(int action, StepResult& result) {
  auto [position, velocity] = state_;
  velocity += (action - 1) * kForce + std::cos(3 * position) * (-kGravity);
  velocity = std::clamp(velocity, -kMaxSpeed, kMaxSpeed);
  position += velocity;
  position = std::clamp(position, kMinPosition, kMaxPosition);
  if (position == kMinPosition && velocity < 0) velocity = 0;
  state_ = {position, velocity};
  result.terminated = position >= kGoalPosition && velocity >= kGoalVelocity;
  result.reward = -1.0;
}

void MountainCar::observe(Observation& observation) const {
  observation.values.resize(2);
  observation.values[0] = static_cast<float>(state_[0]);
  observation.values[1] = static_cast<float>(state_[1]);
}

void register_mountain_car(EnvRegistry& registry) {
  registry.add({"MountainCar-v0",
                "underpowered car in a valley; 3 actions (push left, none, push right)",
                {},
                [](const ParamReader& p) {
                  return std::make_unique<MountainCar>(resolve_time_limit(p, 200));
                }});
}

}  // namespace ilpo::envs

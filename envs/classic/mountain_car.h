#pragma once
/// MountainCar, with the dynamics of Gymnasium's `gymnasium/envs/classic_control/mountain_car.py`
/// (Moore 1990). State: position, velocity; 3 actions (push left, none, push right).

#include "envs/classic/classic_control_env.h"
#include "envs/registry.h"

namespace ilpo::envs {

class MountainCar : public ClassicControlEnv<MountainCar, 2> {
 public:
  static constexpr double kMinPosition = -1.2;
  static constexpr double kMaxPosition = 0.6;
  static constexpr double kMaxSpeed = 0.07;
  static constexpr double kGoalPosition = 0.5;
  static constexpr double kGoalVelocity = 0.0;
  static constexpr double kForce = 0.001;
  static constexpr double kGravity = 0.0025;

  explicit MountainCar(int max_episode_steps);
  void observe(Observation& observation) const override;

 protected:
  void reset_state() override;
  void step_dynamics(int action, StepResult& result) override;
};

void register_mountain_car(EnvRegistry& registry);

}  // namespace ilpo::envs

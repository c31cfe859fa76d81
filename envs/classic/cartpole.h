#pragma once
/// CartPole, with the dynamics, reset distribution, rewards and termination of Gymnasium's
/// `gymnasium/envs/classic_control/cartpole.py` (Barto, Sutton & Anderson 1983; Euler
/// integration, the default). State: x, x_dot, theta, theta_dot.

#include "envs/classic/classic_control_env.h"
#include "envs/registry.h"

namespace ilpo::envs {

struct CartPoleOptions {
  int max_episode_steps = 500;
  bool sutton_barto_reward = false;  ///< Gymnasium's option: 0 per step, -1 on failure
};

class CartPole : public ClassicControlEnv<CartPole, 4> {
 public:
  static constexpr double kGravity = 9.8;
  static constexpr double kMassCart = 1.0;
  static constexpr double kMassPole = 0.1;
  static constexpr double kLength = 0.5;  ///< half the pole's length
  static constexpr double kForceMag = 10.0;
  static constexpr double kTau = 0.02;  ///< seconds between state updates
  static constexpr double kThetaThreshold = 12 * 2 * 3.141592653589793 / 360;
  static constexpr double kXThreshold = 2.4;

  CartPole(const std::string& name, CartPoleOptions options);
  void observe(Observation& observation) const override;

 protected:
  void reset_state() override;
  void step_dynamics(int action, StepResult& result) override;

 private:
  CartPoleOptions options_;
};

void register_cartpole(EnvRegistry& registry);

}  // namespace ilpo::envs

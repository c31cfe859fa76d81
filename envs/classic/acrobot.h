#pragma once
/// Acrobot, with the dynamics of Gymnasium's `gymnasium/envs/classic_control/acrobot.py`
/// (Sutton & Barto 1998 "book" equations, one RK4 step of 0.2 s, angles wrapped to [-pi, pi],
/// velocities clipped). State: theta1, theta2, dtheta1, dtheta2; observation: cos t1, sin t1,
/// cos t2, sin t2, dt1, dt2.

#include "envs/classic/classic_control_env.h"
#include "envs/registry.h"

namespace ilpo::envs {

struct AcrobotOptions {
  int max_episode_steps = 500;
  bool nips_dynamics = false;  ///< the NIPS'94 equations instead of the book's (Gymnasium's option)
  double torque_noise_max = 0.0;  ///< uniform torque noise in [-max, max]
};

class Acrobot : public ClassicControlEnv<Acrobot, 4> {
 public:
  static constexpr double kDt = 0.2;
  static constexpr double kLinkLength1 = 1.0;
  static constexpr double kLinkMass1 = 1.0;
  static constexpr double kLinkMass2 = 1.0;
  static constexpr double kLinkComPos1 = 0.5;
  static constexpr double kLinkComPos2 = 0.5;
  static constexpr double kLinkMoi = 1.0;
  static constexpr double kPi = 3.141592653589793;
  static constexpr double kMaxVel1 = 4 * kPi;
  static constexpr double kMaxVel2 = 9 * kPi;

  Acrobot(const std::string& name, AcrobotOptions options);
  void observe(Observation& observation) const override;

 protected:
  void reset_state() override;
  void step_dynamics(int action, StepResult& result) override;

 private:
  using Augmented = std::array<double, 5>;  ///< state plus the applied torque
  Augmented derivatives(const Augmented& s) const;
  AcrobotOptions options_;
};

void register_acrobot(EnvRegistry& registry);

}  // namespace ilpo::envs

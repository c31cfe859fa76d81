#include "envs/classic/acrobot.h"

#include <algorithm>
#include <cmath>

namespace ilpo::envs {

namespace {
constexpr double kTorques[3] = {-1.0, 0.0, 1.0};

double wrap(double x, double low, double high) {
  const double diff = high - low;
  while (x > high) x = x - diff;
  while (x < low) x = x + diff;
  return x;
}
}  // namespace

Acrobot::Acrobot(const std::string& name, AcrobotOptions options)
    : ClassicControlEnv([&] {
        EnvSpec spec;
        spec.name = name;
        const float v1 = static_cast<float>(kMaxVel1), v2 = static_cast<float>(kMaxVel2);
        spec.observation_space = {
            ObsDtype::Float32, {6}, {-1, -1, -1, -1, -v1, -v2}, {1, 1, 1, 1, v1, v2}};
        spec.num_actions = 3;
        spec.max_episode_steps = options.max_episode_steps;
        spec.reward_threshold = -100.0;
        return spec;
      }()),
      options_(options) {}

void Acrobot::reset_state() {
  // The reference draws float32 values; rounding through float keeps the same distribution.
  for (double& v : state_) v = static_cast<float>(rng_.uniform(-0.1, 0.1));
}

Acrobot::Augmented Acrobot::derivatives(const Augmented& s) const {
  const double m1 = kLinkMass1, m2 = kLinkMass2, l1 = kLinkLength1;
  const double lc1 = kLinkComPos1, lc2 = kLinkComPos2, I1 = kLinkMoi, I2 = kLinkMoi, g = 9.8;
  const double a = s[4];
  const double theta1 = s[0], theta2 = s[1], dtheta1 = s[2], dtheta2 = s[3];
  const double d1 =
      m1 * (lc1 * lc1) + m2 * ((l1 * l1) + (lc2 * lc2) + 2 * l1 * lc2 * std::cos(theta2)) + I1 + I2;
  const double d2 = m2 * ((lc2 * lc2) + l1 * lc2 * std::cos(theta2)) + I2;
  const double phi2 = m2 * lc2 * g * std::cos(theta1 + theta2 - kPi / 2.0);
  const double phi1 = -m2 * l1 * lc2 * (dtheta2 * dtheta2) * std::sin(theta2) -
                      2 * m2 * l1 * lc2 * dtheta2 * dtheta1 * std::sin(theta2) +
                      (m1 * lc1 + m2 * l1) * g * std::cos(theta1 - kPi / 2) + phi2;
  double ddtheta2;
  if (options_.nips_dynamics) {
    ddtheta2 = (a + d2 / d1 * phi1 - phi2) / (m2 * (lc2 * lc2) + I2 - (d2 * d2) / d1);
  } else {
    ddtheta2 =
        (a + d2 / d1 * phi1 - m2 * l1 * lc2 * (dtheta1 * dtheta1) * std::sin(theta2) - phi2) /
        (m2 * (lc2 * lc2) + I2 - (d2 * d2) / d1);
  }
  const double ddtheta1 = -(d2 * ddtheta2 + phi1) / d1;
  return {dtheta1, dtheta2, ddtheta1, ddtheta2, 0.0};
}

void Acrobot::step_dynamics(int action, StepResult& result) {
  double torque = kTorques[action];
  if (options_.torque_noise_max > 0)
    torque += rng_.uniform(-options_.torque_noise_max, options_.torque_noise_max);

  // One classical RK4 step over [0, dt], written as the reference's rk4() does it.
  const Augmented y0 = {state_[0], state_[1], state_[2], state_[3], torque};
  const double dt = kDt, dt2 = kDt / 2.0;
  auto axpy = [](const Augmented& y, double h, const Augmented& k) {
    Augmented out;
    for (int i = 0; i < 5; ++i) out[i] = y[i] + h * k[i];
    return out;
  };
  const Augmented k1 = derivatives(y0);
  const Augmented k2 = derivatives(axpy(y0, dt2, k1));
  const Augmented k3 = derivatives(axpy(y0, dt2, k2));
  const Augmented k4 = derivatives(axpy(y0, dt, k3));
  State next;
  for (int i = 0; i < 4; ++i) next[i] = y0[i] + dt / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);

  next[0] = wrap(next[0], -kPi, kPi);
  next[1] = wrap(next[1], -kPi, kPi);
  next[2] = std::min(std::max(next[2], -kMaxVel1), kMaxVel1);
  next[3] = std::min(std::max(next[3], -kMaxVel2), kMaxVel2);
  state_ = next;

  result.terminated = -std::cos(state_[0]) - std::cos(state_[1] + state_[0]) > 1.0;
  result.reward = result.terminated ? 0.0 : -1.0;
}

void Acrobot::observe(Observation& observation) const {
  observation.values.resize(6);
  float* o = observation.values.data();
  o[0] = static_cast<float>(std::cos(state_[0]));
  o[1] = static_cast<float>(std::sin(state_[0]));
  o[2] = static_cast<float>(std::cos(state_[1]));
  o[3] = static_cast<float>(std::sin(state_[1]));
  o[4] = static_cast<float>(state_[2]);
  o[5] = static_cast<float>(state_[3]);
}

void register_acrobot(EnvRegistry& registry) {
  registry.add({"Acrobot-v1",
                "two-link underactuated pendulum; 3 actions (torque -1, 0, +1)",
                {{"dynamics", "book", "book (Sutton & Barto) or nips (NIPS'94 paper)"},
                 {"torque_noise_max", "0", "uniform noise added to the torque"}},
                [](const ParamReader& p) {
                  AcrobotOptions options;
                  options.max_episode_steps = resolve_time_limit(p, 500);
                  options.nips_dynamics = p.get_choice("dynamics", {"book", "nips"}) == "nips";
                  options.torque_noise_max = p.get_double("torque_noise_max");
                  return std::make_unique<Acrobot>("Acrobot-v1", options);
                }});
}

}  // namespace ilpo::envs

#include "envs/classic/cartpole.h"

#include <cmath>
#include <limits>

namespace ilpo::envs {

namespace {
EnvSpec cartpole_spec(const std::string& name, int max_steps, double threshold) {
  const float inf = std::numeric_limits<float>::infinity();
  const float x_high = static_cast<float>(CartPole::kXThreshold * 2);
  const float theta_high = static_cast<float>(CartPole::kThetaThreshold * 2);
  EnvSpec spec;
  spec.name = name;
  spec.observation_space = {
      ObsDtype::Float32, {4}, {-x_high, -inf, -theta_high, -inf}, {x_high, inf, theta_high, inf}};
  spec.num_actions = 2;
  spec.max_episode_steps = max_steps;
  spec.reward_threshold = threshold;
  return spec;
}
}  // namespace

CartPole::CartPole(const std::string& name, CartPoleOptions options)
    : ClassicControlEnv(
          cartpole_spec(name, options.max_episode_steps, name == "CartPole-v0" ? 195.0 : 475.0)),
      options_(options) {}

void CartPole::reset_state() {
  for (double& v : state_) v = rng_.uniform(-0.05, 0.05);
}

void CartPole::step_dynamics(int action, StepResult& result) {
  // Same operation order as the reference so results agree to the last bits.
  const double total_mass = kMassPole + kMassCart;
  const double polemass_length = kMassPole * kLength;
  auto [x, x_dot, theta, theta_dot] = state_;
  const double force = action == 1 ? kForceMag : -kForceMag;
  const double costheta = std::cos(theta);
  const double sintheta = std::sin(theta);
  const double temp = (force + polemass_length * (theta_dot * theta_dot) * sintheta) / total_mass;
  const double thetaacc = (kGravity * sintheta - costheta * temp) /
                          (kLength * (4.0 / 3.0 - kMassPole * (costheta * costheta) / total_mass));
  const double xacc = temp - polemass_length * thetaacc * costheta / total_mass;
  x = x + kTau * x_dot;
  x_dot = x_dot + kTau * xacc;
  theta = theta + kTau * theta_dot;
  theta_dot = theta_dot + kTau * thetaacc;
  state_ = {x, x_dot, theta, theta_dot};

  result.terminated =
      x < -kXThreshold || x > kXThreshold || theta < -kThetaThreshold || theta > kThetaThreshold;
  // The base class refuses steps past the end, so Gymnasium's steps_beyond_terminated case
  // (reward 0 after termination) cannot arise.
  if (options_.sutton_barto_reward)
    result.reward = result.terminated ? -1.0 : 0.0;
  else
    result.reward = 1.0;
}

void CartPole::observe(Observation& observation) const {
  observation.values.resize(4);
  for (int i = 0; i < 4; ++i) observation.values[i] = static_cast<float>(state_[i]);
}

void register_cartpole(EnvRegistry& registry) {
  for (const auto& [name, limit] :
       {std::pair<const char*, int>{"CartPole-v0", 200}, {"CartPole-v1", 500}}) {
    const std::string env_name = name;
    const int registered_limit = limit;
    registry.add({env_name,
                  "pole balancing on a cart; 2 actions (push left, push right)",
                  {{"sutton_barto_reward", "false", "reward 0 per step and -1 on failure"}},
                  [env_name, registered_limit](const ParamReader& p) {
                    CartPoleOptions options;
                    options.max_episode_steps = resolve_time_limit(p, registered_limit);
                    options.sutton_barto_reward = p.get_bool("sutton_barto_reward");
                    return std::make_unique<CartPole>(env_name, options);
                  }});
  }
}

}  // namespace ilpo::envs

#pragma once
/// Hand-written controllers for the classic-control tasks. Each reads only the observation.

#include "envs/experts/expert.h"

namespace ilpo::envs {

/// Push towards where the pole is falling: a = 1 iff 3*theta + theta_dot > 0.
class CartPoleExpert : public Expert {
 public:
  std::string name() const override { return "scripted"; }
  int act(const Env& env, const Observation& observation) override;
};

/// Pumps energy into the swing: torque along the second joint's velocity when it moves fast,
/// else against the first joint's velocity.
class AcrobotExpert : public Expert {
 public:
  std::string name() const override { return "scripted"; }
  int act(const Env& env, const Observation& observation) override;
};

/// Bang-bang swing-up: push one way for k steps, then always along the velocity. The first
/// direction and k are chosen by simulating every candidate on a clone of the (deterministic)
/// env, re-planned each step until the opening push is over, so random actions mixed into
/// demonstrations are corrected for. Pushing along the velocity alone scores about -127.
class MountainCarExpert : public Expert {
 public:
  static constexpr int kMaxOpening = 80;  ///< longest opening push considered
  std::string name() const override { return "scripted"; }
  void begin_episode() override { opening_done_ = false; }
  int act(const Env& env, const Observation& observation) override;

 private:
  bool opening_done_ = false;
};

}  // namespace ilpo::envs

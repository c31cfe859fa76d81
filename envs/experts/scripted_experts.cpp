#include "envs/experts/scripted_experts.h"

#include <cmath>

namespace ilpo::envs {

int CartPoleExpert::act(const Env&, const Observation& o) {
  return 3.0f * o.values[2] + o.values[3] > 0.0f ? 1 : 0;
}

int AcrobotExpert::act(const Env&, const Observation& o) {
  const float dtheta1 = o.values[4], dtheta2 = o.values[5];
  // Follow the second joint while it swings fast; otherwise push against the first link's motion,
  // which pumps energy into the swing (measured: about -84 over 100 episodes, where the
  // controller in tests/data/golden_README.md gets about -88 and a sign error of it -109).
  if (std::fabs(dtheta2) > 0.3f) return dtheta2 > 0 ? 2 : 0;
  return dtheta1 > 0 ? 0 : 2;
}

namespace {
int push_along_velocity(const Observation& o) {
  return o.values[1] >= 0 ? 2 : 0;
}

/// Steps to the goal when pushing `direction` for `opening` steps and along the velocity after;
/// a large number when the time limit comes first.
int steps_to_goal(const Env& env, int direction, int opening) {
  auto sim = env.clone();
  StepResult r;
  sim->observe(r.observation);
  for (int n = 1;; ++n) {
    sim->step(n <= opening ? direction : push_along_velocity(r.observation), r);
    if (r.terminated) return n;
    if (r.truncated) return 1 << 30;
  }
}
}  // namespace

int MountainCarExpert::act(const Env& env, const Observation& o) {
  if (opening_done_) return push_along_velocity(o);
  int best_steps = steps_to_goal(env, 0, 0), best_direction = 0, best_opening = 0;
  for (int direction : {0, 2})
    for (int opening = 1; opening <= kMaxOpening; ++opening) {
      const int steps = steps_to_goal(env, direction, opening);
      if (steps < best_steps)
        best_steps = steps, best_direction = direction, best_opening = opening;
    }
  if (best_opening == 0) {
    opening_done_ = true;
    return push_along_velocity(o);
  }
  return best_direction;
}

}  // namespace ilpo::envs

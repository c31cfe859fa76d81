#pragma once
/// LineWalk-v0: a point on the line [-1, 1]. Two actions, 0 steps left and 1 steps right, by
/// `step_size`; the point cannot go below -1. An episode starts uniformly in [-0.9, 0] and ends
/// (terminated) when the point reaches +1; every step costs -1, so the return is minus the number
/// of steps. The time limit is 50 steps. The observation is the position, float32[1].

#include <memory>

#include "envs/env.h"
#include "envs/random.h"
#include "envs/registry.h"

namespace line_walk {

class LineWalkEnv : public ilpo::envs::Env {
 public:
  static constexpr const char* kName = "LineWalk-v0";
  static constexpr int kDefaultTimeLimit = 50;

  LineWalkEnv(double step_size, int max_episode_steps);

  const ilpo::envs::EnvSpec& spec() const override { return spec_; }
  void observe(ilpo::envs::Observation& observation) const override;
  std::unique_ptr<ilpo::envs::Env> clone() const override;
  bool has_state_vector() const override { return true; }
  std::vector<double> state_vector() const override { return {position_}; }

 protected:
  void seed(uint64_t seed) override { rng_.reseed(seed); }
  void reset_state() override;
  void step_dynamics(int action, ilpo::envs::StepResult& result) override;
  void load_state_vector(const std::vector<double>& state) override;

 private:
  ilpo::envs::EnvSpec spec_;
  ilpo::envs::Rng rng_;
  double step_size_;
  double position_ = 0.0;
};

/// Adds LineWalk-v0 with its parameter `step_size` (and the common `max_episode_steps`).
void register_line_walk(ilpo::envs::EnvRegistry& registry);

}  // namespace line_walk

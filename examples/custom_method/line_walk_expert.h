#pragma once
/// LineWalk-v0's scripted expert: it steps right, towards the goal at +1, in every state.

#include "envs/experts/expert.h"

namespace line_walk {

class StepRightExpert : public ilpo::envs::Expert {
 public:
  std::string name() const override { return "scripted"; }
  int act(const ilpo::envs::Env& env, const ilpo::envs::Observation& observation) override;
};

/// Adds the expert `scripted` for LineWalk-v0.
void register_line_walk_expert(ilpo::envs::ExpertRegistry& registry);

}  // namespace line_walk

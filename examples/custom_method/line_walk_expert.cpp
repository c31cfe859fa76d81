#include "line_walk_expert.h"

#include "line_walk_env.h"

namespace line_walk {

int StepRightExpert::act(const ilpo::envs::Env&, const ilpo::envs::Observation&) {
  return 1;
}

void register_line_walk_expert(ilpo::envs::ExpertRegistry& registry) {
  registry.add({LineWalkEnv::kName, "scripted", "steps right, towards the goal, in every state",
                [](const ilpo::envs::EnvSpec&) { return std::make_unique<StepRightExpert>(); }});
}

}  // namespace line_walk

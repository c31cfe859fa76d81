#include "plugins.h"

#include "envs/experts/expert.h"
#include "envs/registry.h"
#include "ilpo/methods/method_registry.h"
#include "line_walk_env.h"
#include "line_walk_expert.h"

namespace line_walk {

void register_plugins() {
  register_line_walk(ilpo::envs::env_registry());
  register_line_walk_expert(ilpo::envs::expert_registry());
  register_lookahead_method(ilpo::methods::method_registry());
}

}  // namespace line_walk

#include "envs/classic/acrobot.h"
#include "envs/classic/cartpole.h"
#include "envs/classic/mountain_car.h"
#include "envs/coinrun/coinrun_env.h"
#include "envs/registry.h"

namespace ilpo::envs {

void register_builtin_envs(EnvRegistry& registry) {
  register_cartpole(registry);
  register_acrobot(registry);
  register_mountain_car(registry);
  coinrun::register_coinrun(registry);
}

}  // namespace ilpo::envs

// `ilpo eval CHECKPOINT --env NAME --episodes N`: greedy episodes of any method's saved policy
// (methods::load_policy: ILPO's step 2, BC, BCO, LAPO, or a plug-in method's), optionally under
// a run's other evaluation protocol (--epsilon, --max-steps: schedule.eval_epsilon and
// schedule.eval_max_steps, through the runner's own evaluation_options; the random actions come
// from --seed's kEvalRandomActions stream).
#include <cstdio>

#include "base/input_error.h"
#include "envs/random.h"
#include "envs/registry.h"
#include "experiments/cli/cli_checks.h"
#include "experiments/cli/commands.h"
#include "experiments/runner/evaluation_protocol.h"
#include "ilpo/eval/greedy_eval.h"
#include "ilpo/methods/saved_policy.h"
#include "ilpo/seed_streams.h"

namespace ilpo::cli {

namespace {

struct EvalArgs {
  std::string checkpoint;
  std::string env;
  std::string env_params;
  int episodes = 10;
  uint64_t seed = 0;
  double epsilon = 0.0;
  int max_steps = 0;
  std::string device = "cpu";
};

void run_eval(const EvalArgs& args) {
  const envs::EnvParams params = envs::parse_env_params(args.env_params);
  const envs::VectorEnv::Factory make = [&] { return envs::make_env(args.env, params); };
  const auto policy = methods::load_policy(args.checkpoint, args.device);
  policy->check_fits(make()->spec());
  config::ScheduleConfig protocol_keys;  // the run's evaluation keys, from the command line
  protocol_keys.eval_epsilon = args.epsilon;
  protocol_keys.eval_max_steps = args.max_steps;
  const auto result = eval::evaluate_greedy(
      *policy, make,
      runner::evaluation_options(protocol_keys, args.episodes, args.seed,
                                 envs::derive_seed(args.seed, seed_streams::kEvalRandomActions)));
  char protocol[128] = "";
  if (args.epsilon > 0.0 || args.max_steps > 0)
    std::snprintf(protocol, sizeof protocol, "; random actions %g, step cap %d", args.epsilon,
                  args.max_steps);
  std::printf("%s (%s) on %s: return %.2f ± %.2f over %d episodes (seeds %llu..%llu%s)\n",
              policy->path().c_str(), policy->method().c_str(), args.env.c_str(), result.mean,
              result.std, result.episodes, static_cast<unsigned long long>(args.seed),
              static_cast<unsigned long long>(args.seed + args.episodes - 1), protocol);
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  auto* cmd =
      app.add_subcommand("eval", "greedy episodes of a saved policy (any method's checkpoint)");
  cmd->add_option("checkpoint", args->checkpoint,
                  "ilpo_step2.pt, bc.pt, bco.pt, lapo.pt, or a run's seed_S directory")
      ->required();
  cmd->add_option("--env", args->env, "environment name")->required();
  cmd->add_option("--env-param", args->env_params, "key=value,... environment parameters");
  cmd->add_option("--episodes", args->episodes, "episodes, run as one batch")->check(kPositive);
  cmd->add_option("--seed", args->seed, "episode i is reset with seed + i")->check(kSeed);
  cmd->add_option("--epsilon", args->epsilon,
                  "each action uniformly random with this probability (schedule.eval_epsilon)")
      ->check(kProbability);
  cmd->add_option("--max-steps", args->max_steps,
                  "end episodes after this many steps, 0: the env's own limit "
                  "(schedule.eval_max_steps)")
      ->check(kNonNegative);
  cmd->add_option("--device", args->device, "cpu or cuda");
  cmd->callback([args] { run_eval(*args); });
}

}  // namespace ilpo::cli

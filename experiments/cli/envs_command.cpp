// `ilpo envs list` (environments, their parameters and experts), `ilpo envs verify` and
// `ilpo envs describe-level` (what CoinRun levels contain, and whether the planner solves them).
#include <cstdio>
#include <map>

#include "base/input_error.h"
#include "envs/coinrun/coinrun_describe.h"
#include "envs/coinrun/coinrun_env.h"
#include "envs/experts/expert.h"
#include "envs/golden_replay.h"
#include "envs/registry.h"
#include "experiments/cli/commands.h"

namespace ilpo::cli {

namespace {

void list_envs() {
  for (const auto& r : envs::env_registry().registrations()) {
    const auto env = envs::make_env(r.name);
    std::printf("%s\n    %s\n", envs::describe(env->spec()).c_str(), r.description.c_str());
    for (const auto& p : r.params)
      std::printf("    --env-param %s=%s  %s\n", p.name.c_str(), p.default_value.c_str(),
                  p.help.c_str());
    for (const auto& e : envs::expert_registry().registrations())
      if (e.env == r.name)
        std::printf("    expert %s  %s\n", e.name.c_str(), e.description.c_str());
  }
}

void verify_env(const std::string& env_name, const std::string& env_params,
                const std::string& csv) {
  auto env = envs::make_env(env_name, envs::parse_env_params(env_params));
  const envs::ReplayReport r = envs::replay_reference_csv(*env, csv);
  std::printf("%s vs %s: %lld rows\n", env_name.c_str(), csv.c_str(),
              static_cast<long long>(r.rows));
  std::printf("  max state error        %.3g (tolerance 1e-9, abs below 1, rel above)\n",
              r.max_state_error);
  std::printf("  max observation error  %.3g (tolerance 2.5e-7)\n", r.max_observation_error);
  std::printf(
      "  mismatched rows: state %lld, observation %lld, reward %lld, flags %lld\n",
      static_cast<long long>(r.state_mismatches), static_cast<long long>(r.observation_mismatches),
      static_cast<long long>(r.reward_mismatches), static_cast<long long>(r.flag_mismatches));
  if (!r.ok()) {
    std::printf("  first mismatch: %s\nFAIL\n", r.first_mismatch.c_str());
    set_exit_status(1);
  } else {
    std::printf("OK\n");
  }
}

/// The planner's episode on the env's current level, played closed-loop to the time limit:
/// whether it reached the coin, and in how many steps.
std::pair<bool, int> planner_episode(envs::Env& env, const envs::Observation& first) {
  auto planner = envs::make_expert("planner", env.spec());
  planner->begin_episode();
  envs::Observation obs = first;
  envs::StepResult r;
  double total = 0;
  int steps = 0, coin_step = 0;
  do {
    env.step(planner->act(env, obs), r);
    ++steps;
    if (r.reward > 0 && total <= 0) coin_step = steps;
    total += r.reward;
    std::swap(obs, r.observation);
  } while (!r.terminated && !r.truncated);
  return {total > 0, coin_step};
}

void describe_levels(const std::string& env_name, const std::string& env_params, int first,
                     int count, bool plan) {
  auto env = envs::make_env(env_name, envs::parse_env_params(env_params));
  auto* coinrun = dynamic_cast<envs::coinrun::CoinRunEnv*>(env.get());
  if (!coinrun) throw InputError("describe-level needs a CoinRun environment, got " + env_name);
  if (first < 0 || count < 1) throw InputError("describe-level: --level >= 0 and --count >= 1");
  std::map<int, std::pair<int, int>> by_difficulty;  // difficulty -> (solved, levels)
  for (int level = first; level < first + count; ++level) {
    envs::Observation obs;
    coinrun->reset_to_level(static_cast<uint32_t>(level), obs);
    const auto& l = coinrun->level();
    std::string line =
        count == 1 ? envs::coinrun::describe_level(l) : envs::coinrun::level_summary(l) + "\n";
    if (plan) {
      const auto [solved, steps] = planner_episode(*env, obs);
      auto& tally = by_difficulty[l.difficulty];
      tally.first += solved ? 1 : 0;
      ++tally.second;
      line += std::string(count == 1 ? "  " : "    ") +
              (solved ? "the planner reaches the coin in " + std::to_string(steps) + " steps"
                      : std::string("the planner does not reach the coin")) +
              "\n";
    }
    std::fputs(line.c_str(), stdout);
  }
  if (plan && count > 1)
    for (const auto& [difficulty, tally] : by_difficulty)
      std::printf("difficulty %d: the planner reaches the coin on %d of %d levels (%.1f%%)\n",
                  difficulty, tally.first, tally.second, 100.0 * tally.first / tally.second);
}

}  // namespace

void add_envs_command(CLI::App& app) {
  auto* envs_cmd = app.add_subcommand("envs", "list and check environments");
  envs_cmd->require_subcommand(1);
  envs_cmd->add_subcommand("list", "print the registered environments, their specs and parameters")
      ->callback(list_envs);

  auto* verify = envs_cmd->add_subcommand(
      "verify", "replay a reference trajectory CSV (golden format) against an environment");
  auto env_name = std::make_shared<std::string>();
  auto env_params = std::make_shared<std::string>();
  auto csv = std::make_shared<std::string>();
  verify->add_option("--env", *env_name, "environment name")->required();
  verify->add_option("--env-param", *env_params, "key=value,... environment parameters");
  verify->add_option("file", *csv, "reference CSV")->required();
  verify->callback([=] { verify_env(*env_name, *env_params, *csv); });

  auto* describe = envs_cmd->add_subcommand(
      "describe-level",
      "print what CoinRun levels contain: difficulty, length, pits, hazards, enemies, crates, "
      "the coin");
  auto d_env = std::make_shared<std::string>("CoinRun");
  auto d_params = std::make_shared<std::string>();
  auto d_level = std::make_shared<int>(0);
  auto d_count = std::make_shared<int>(1);
  auto d_plan = std::make_shared<bool>(false);
  describe->add_option("--env", *d_env, "environment name (CoinRun)");
  describe->add_option("--env-param", *d_params,
                       "key=value,... environment parameters (e.g. rules=coinrun2018)");
  describe->add_option("--level", *d_level, "level seed (the first, with --count)");
  describe->add_option("--count", *d_count,
                       "describe this many levels from --level, one line each");
  describe->add_flag("--plan", *d_plan,
                     "also play each level with the planner expert (to the time limit) and say "
                     "whether it reaches the coin; with --count, the rate per difficulty");
  describe->callback([=] { describe_levels(*d_env, *d_params, *d_level, *d_count, *d_plan); });
}

}  // namespace ilpo::cli

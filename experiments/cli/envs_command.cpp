// `ilpo envs list` (environments, their parameters and experts) and `ilpo envs verify`.
#include <cstdio>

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
}

}  // namespace ilpo::cli

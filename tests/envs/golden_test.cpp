// Every row of the Gymnasium reference trajectories must match our environments.
#include <catch2/catch.hpp>

#include "envs/golden_replay.h"
#include "envs/registry.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

using namespace ilpo::envs;

TEST_CASE("classic-control envs match Gymnasium's reference trajectories row by row",
          "[envs][golden]") {
  const auto [env_name, file] = GENERATE(table<std::string, std::string>({
      {"CartPole-v1", "cartpole-v1.csv"},
      {"Acrobot-v1", "acrobot-v1.csv"},
      {"MountainCar-v0", "mountaincar-v0.csv"},
  }));
  auto env = make_env(env_name);
  const ReplayReport report =
      replay_reference_csv(*env, std::string(ILPO_TEST_DATA_DIR) + "/" + file);
  INFO(env_name << ": " << report.first_mismatch);
  CHECK(report.rows > 1000);
  CHECK(report.max_state_error <= 1e-9);
  CHECK(report.max_observation_error <= 2.5e-7);
  CHECK(report.state_mismatches == 0);
  CHECK(report.observation_mismatches == 0);
  CHECK(report.reward_mismatches == 0);
  CHECK(report.flag_mismatches == 0);
}

TEST_CASE("the reference files exercise terminations and truncations", "[envs][golden]") {
  // Guards the row test against passing on files that never reach an episode's end.
  const auto [env_name, file] = GENERATE(table<std::string, std::string>({
      {"CartPole-v1", "cartpole-v1.csv"},
      {"Acrobot-v1", "acrobot-v1.csv"},
      {"MountainCar-v0", "mountaincar-v0.csv"},
  }));
  auto env = make_env(env_name);
  const ReplayReport report =
      replay_reference_csv(*env, std::string(ILPO_TEST_DATA_DIR) + "/" + file);
  INFO(env_name);
  CHECK(report.terminations > 0);
  CHECK(report.truncations > 0);
  CHECK(report.ok());
}

TEST_CASE("a perturbed reference row is reported as a mismatch", "[envs][golden]") {
  // Replaying a file whose recorded next state was nudged by 1e-6 must fail: the replay can fail.
  const std::string path = std::string(ILPO_TEST_DATA_DIR) + "/mountaincar-v0.csv";
  std::ifstream in(path);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  // next_state0 is the 9th column (0-based 8) of the MountainCar file.
  std::vector<std::string> fields;
  std::stringstream s(row);
  for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
  fields[8] = std::to_string(std::stod(fields[8]) + 1e-6);
  std::string joined;
  for (size_t i = 0; i < fields.size(); ++i) joined += (i ? "," : "") + fields[i];
  const std::string tmp = "/tmp/ilpo_perturbed_mc_" + std::to_string(::getpid()) + ".csv";
  std::ofstream(tmp) << header << "\n" << joined << "\n";
  auto env = make_env("MountainCar-v0");
  const ReplayReport report = replay_reference_csv(*env, tmp);
  std::remove(tmp.c_str());
  CHECK(report.rows == 1);
  CHECK(report.state_mismatches == 1);
  CHECK_FALSE(report.ok());
}

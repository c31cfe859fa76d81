#include <catch2/catch.hpp>

#include <fstream>
#include <regex>

#include "cli_support.h"

TEST_CASE("ilpo envs verify reports zero mismatches on every golden file", "[cli][envs]") {
  const auto [env, file] =
      GENERATE(table<std::string, std::string>({{"CartPole-v1", "cartpole-v1.csv"},
                                                {"Acrobot-v1", "acrobot-v1.csv"},
                                                {"MountainCar-v0", "mountaincar-v0.csv"}}));
  const auto r = run_ilpo("envs verify --env " + env + " " + data_file(file));
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK_THAT(r.output, Catch::Contains("state 0, observation 0, reward 0, flags 0"));
}

TEST_CASE("ilpo envs verify fails on the wrong environment's file", "[cli][envs]") {
  // CartPole-v0's time limit is 200: the v1 file's episodes past step 200 disagree on truncation.
  const auto r = run_ilpo("envs verify --env CartPole-v0 " + data_file("cartpole-v1.csv"));
  INFO(r.output);
  CHECK(r.status == 1);
  CHECK_THAT(r.output, Catch::Contains("FAIL"));
}

TEST_CASE("ilpo envs verify gives one clear line and exit 2 on bad input", "[cli][envs]") {
  auto r = run_ilpo("envs verify --env CartPole-v9 " + data_file("cartpole-v1.csv"));
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("unknown environment 'CartPole-v9'") &&
                           Catch::Contains("CartPole-v1"));
  r = run_ilpo("envs verify --env CartPole-v1 /nonexistent.csv");
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("/nonexistent.csv"));
  r = run_ilpo("envs verify --env MountainCar-v0 " + data_file("cartpole-v1.csv"));
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("state columns"));
}

TEST_CASE("ilpo envs list shows every environment with its spec and parameters", "[cli][envs]") {
  const auto r = run_ilpo("envs list");
  CHECK(r.status == 0);
  CHECK_THAT(r.output, Catch::Contains("CartPole-v0 obs float32[4] actions 2 max_steps 200"));
  CHECK_THAT(r.output, Catch::Contains("Acrobot-v1 obs float32[6] actions 3 max_steps 500"));
  CHECK_THAT(r.output, Catch::Contains("MountainCar-v0 obs float32[2] actions 3 max_steps 200"));
  CHECK_THAT(r.output, Catch::Contains("torque_noise_max"));
}

TEST_CASE("ilpo --version names the version, commit, LibTorch, BLAS and CUDA", "[cli]") {
  const auto r = run_ilpo("--version");
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK(std::regex_search(r.output, std::regex(R"(^ilpo \d+\.\d+\.\d+\n)")));
  CHECK(std::regex_search(r.output, std::regex(R"(\ngit commit: ([0-9a-f]{40}|unknown)\n)")));
  CHECK(std::regex_search(r.output, std::regex(R"(\nLibTorch: \d+\.\d+)")));
  CHECK_THAT(r.output, Catch::Contains("\nBLAS: ") && Catch::Contains("\nCUDA: "));
}

TEST_CASE("ilpo envs describe-level prints a CoinRun level's contents", "[cli][envs]") {
  auto r = run_ilpo(
      "envs describe-level --env CoinRun --level 2973 --env-param rules=coinrun2018,resolution=64 "
      "--plan");
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK_THAT(r.output, Catch::Contains("level 2973 (coinrun2018): difficulty 3, length 22") &&
                           Catch::Contains("pit x 11-14 (width 4) holding lava 1 high") &&
                           Catch::Contains("trapped pits 1") && Catch::Contains("saw at (20, 6)") &&
                           Catch::Contains("coin at (23, 6)") &&
                           Catch::Contains("the planner reaches the coin in"));
  r = run_ilpo("envs describe-level --level 0 --count 30 --env-param rules=coinrun2018 --plan");
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK(std::regex_search(r.output, std::regex(R"(\nlevel 29 \(coinrun2018\): difficulty \d)")));
  CHECK(std::regex_search(
      r.output, std::regex(R"(difficulty 1: the planner reaches the coin on \d+ of \d+ levels)")));
  r = run_ilpo("envs describe-level --env CartPole-v1 --level 0");
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("needs a CoinRun environment"));
}

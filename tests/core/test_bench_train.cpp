// `ilpo bench train`: runs the real command (quick settings) and checks its JSON records. The
// figures themselves are timings and are not asserted beyond being finite and positive.
#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "experiments/cli_support.h"

TEST_CASE("ilpo bench train writes its figures as JSON records", "[bench_train]") {
  REQUIRE(std::filesystem::exists(ILPO_BINARY));
  TempDir dir("bench-train");
  const std::string json = (dir.path / "train.json").string();
  const CommandResult r = run_ilpo(
      "bench train --reps 1 --steps 20 --ensemble 2 --only step1,classifiers,online,ensemble "
      "--json " +
      json);
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("threads: torch intra-op 1") != std::string::npos);

  const nlohmann::json records = nlohmann::json::parse(std::ifstream(json));
  REQUIRE(records.is_array());
  std::map<std::pair<std::string, std::string>, nlohmann::json> by_key;
  for (const auto& rec : records) {
    REQUIRE(rec.size() == 5);
    for (const char* key : {"name", "env", "unit"}) REQUIRE(rec.at(key).is_string());
    REQUIRE(rec.at("value").is_number());
    REQUIRE(rec.at("threads").is_number_integer());
    const double v = rec.at("value").get<double>();
    INFO(rec.dump());
    CHECK(std::isfinite(v));
    CHECK(v > 0.0);
    by_key[{rec.at("name").get<std::string>(), rec.at("env").get<std::string>()}] = rec;
  }
  for (const std::string env : {"CartPole-v1", "Acrobot-v1"}) {
    INFO(env);
    REQUIRE(by_key.count({"step1_gradient_step", env}));
    CHECK(by_key[{"step1_gradient_step", env}].at("unit") == "us");
    CHECK(by_key[{"step1_gradient_step", env}].at("threads") == 1);
    CHECK(by_key.count({"step2_interaction", env}));
    CHECK(by_key.count({"eval_episodes_per_s", env}));
    CHECK(by_key.count({"env_steps_per_s", env}));
  }
  for (const std::string env : {"CartPole-v1", "Acrobot-v1", "MountainCar-v0"})
    for (const std::string name :
         {"bc_update", "bco_inverse_update", "bco_policy_update", "bco_relabel"}) {
      INFO(name << " " << env);
      for (const std::string suffix : {"", "_autograd", "_arithmetic_bound", "_mflop"})
        CHECK(by_key.count({name + suffix, env}));
    }
  // BC's update at CartPole sizes: 32 rows through 4 -> 128 -> 256 -> 2, forward and backward
  // (no input gradient for the first layer): 6.46 MFLOP.
  const double bc = by_key[{"bc_update_mflop", "CartPole-v1"}].at("value");
  CHECK(bc == Approx(6.455).epsilon(0.01));
  // The inverse model runs its embedding over s and s': about twice BC's work.
  CHECK(by_key[{"bco_inverse_update_mflop", "CartPole-v1"}].at("value").get<double>() > 1.9 * bc);
  CHECK(by_key.count({"ensemble2_step1_seed_steps_per_s", "CartPole-v1"}));
  CHECK(by_key.count({"sequential_step1_seed_steps_per_s", "CartPole-v1"}));
  // The paper-layout step at CartPole sizes is about 32 MFLOP (the PyTorch reference's count).
  const double paper = by_key[{"step1_mflop_paper_layout", "CartPole-v1"}].at("value");
  CHECK(paper > 30.0);
  CHECK(paper < 34.0);
  // Our split decoder layer does less work than the concatenated one.
  CHECK(by_key[{"step1_mflop", "CartPole-v1"}].at("value").get<double>() < paper);
}

TEST_CASE("ilpo bench train rejects an unwritable --json before measuring", "[bench_train]") {
  const CommandResult r = run_ilpo("bench train --json /nonexistent-dir/x.json");
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK(r.output.find("/nonexistent-dir") != std::string::npos);
}

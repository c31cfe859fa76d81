#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "cli_support.h"
#include "envs/input_error.h"
#include "experiments/config/config_schema.h"
#include "experiments/config/config_tree.h"
#include "experiments/config/experiment_config.h"

using ilpo::InputError;
using ilpo::config::ConfigTree;

TEST_CASE("a config fills defaults, reads nested keys and applies --set overrides", "[config]") {
  ConfigTree tree = ConfigTree::load_string(
      "env: {name: Acrobot-v1}\nilpo:\n  epochs: 7\nseeds: [3, 4]\n", "t.yaml");
  CHECK(tree.get_string("env.name") == "Acrobot-v1");
  CHECK(tree.get_int("ilpo.epochs") == 7);
  CHECK(tree.get_int("ilpo.batch_size") == 32);  // default
  CHECK(tree.get_seeds("seeds") == std::vector<uint64_t>{3, 4});
  tree.apply_override("seeds=5");
  CHECK(tree.get_seeds("seeds") == std::vector<uint64_t>{0, 1, 2, 3, 4});
  tree.apply_override("seeds=[101,102]");
  CHECK(tree.get_seeds("seeds") == std::vector<uint64_t>{101, 102});
  tree.apply_override("ilpo.latent_actions=3");
  CHECK(tree.get_int("ilpo.latent_actions") == 3);
  tree.apply_override("env.params.max_episode_steps=100");
  CHECK(tree.get_map("env.params").at("max_episode_steps") == "100");
  const auto experiment = ilpo::config::to_experiment_config(tree, "t");
  CHECK(experiment.ilpo.step1_epochs == 7);
  CHECK(experiment.env.params.at("max_episode_steps") == "100");
  // The resolved YAML reads back to the same values.
  const ConfigTree again = ConfigTree::load_string(tree.to_yaml(), "resolved");
  CHECK(again.get_seeds("seeds") == std::vector<uint64_t>{101, 102});
  CHECK(again.get_int("ilpo.epochs") == 7);
  CHECK(again.get_map("env.params").at("max_episode_steps") == "100");
}

TEST_CASE("bad configs give one line naming the file, the key and what was expected", "[config]") {
  auto error_of = [](const std::string& yaml) {
    try {
      const ConfigTree tree = ConfigTree::load_string(yaml, "bad.yaml");
      ilpo::config::to_experiment_config(tree, "bad");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error_of("ilpo: {epoch: 3}"), Catch::Contains("bad.yaml:1") &&
                                               Catch::Contains("unknown key 'ilpo.epoch'") &&
                                               Catch::Contains("did you mean 'ilpo.epochs'"));
  CHECK_THAT(error_of("ilpo:\n  epochs: many\n"),
             Catch::Contains("bad.yaml:2") && Catch::Contains("expected an integer"));
  CHECK_THAT(error_of("ilpo: {epochs: -1}"), Catch::Contains("outside the allowed range"));
  CHECK_THAT(error_of("seeds: []"), Catch::Contains("seed list is empty"));
  CHECK_THAT(error_of("seeds: [1, -2]"), Catch::Contains("seeds must be integers >= 0"));
  CHECK_THAT(error_of("method: dagger"), Catch::Contains("expected one of"));
  CHECK_THAT(error_of("env: {name: Pong-v5}"),
             Catch::Contains("bad.yaml") && Catch::Contains("unknown environment"));
  CHECK_THAT(error_of("env: {name: CartPole-v1, params: {gravity: 3}}"),
             Catch::Contains("unknown parameter 'gravity'"));
  CHECK_THAT(error_of("demos: {generate: {noise: 1.5}}"), Catch::Contains("demos.generate.noise"));
  CHECK_THAT(error_of("ilpo: [1, 2]"), Catch::Contains("expected a map"));
  CHECK_THAT(error_of("env: {name: CartPole-v1\n"), Catch::Contains("YAML syntax error"));
  CHECK_THAT(error_of("ilpo: {normalize: maybe}"), Catch::Contains("expected true or false"));
  ConfigTree tree;
  CHECK_THROWS_WITH(tree.apply_override("ilpo.epochz=3"),
                    Catch::Contains("did you mean 'ilpo.epochs'"));
  CHECK_THROWS_WITH(tree.apply_override("seeds"), Catch::Contains("expected key=value"));
}

TEST_CASE("ilpo run rejects a bad config with exit 2 and writes nothing", "[config][cli]") {
  TempDir dir("badconfig");
  const std::string config = dir.str() + "/bad.yaml";
  std::ofstream(config) << "env: {name: CartPole-v1}\nilpo: {epochs: 0}\n";
  const std::string out = dir.str() + "/results";
  const auto r = run_ilpo("run " + config + " --out " + out);
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("bad.yaml") && Catch::Contains("ilpo.epochs"));
  CHECK_FALSE(std::filesystem::exists(out));
  const auto missing = run_ilpo("run " + dir.str() + "/missing.yaml --out " + out);
  CHECK(missing.status == 2);
  CHECK_THAT(missing.output, Catch::Contains("missing.yaml"));
}

TEST_CASE("docs/config.md is the generated key table", "[config][docs]") {
  std::ifstream in(std::string(ILPO_TEST_DATA_DIR) + "/../../docs/config.md");
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  INFO("regenerate with: build/ilpo config describe --markdown > docs/config.md");
  CHECK(text.str() == ilpo::config::describe_schema(true));
}

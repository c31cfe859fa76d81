// Datasets written by DatasetWriter load back value for value, with their metadata.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "ilpo/data/metadata_json.h"
#include "test_support.h"

using namespace ilpo;
using namespace ilpo::data;
using namespace ilpo::data::testing;

TEST_CASE("a CartPole rollout round-trips through the dataset files", "[data]") {
  TempDir tmp;
  const std::string dir = tmp / "cartpole";
  const std::vector<Episode> written = write_cartpole_dataset(dir, 5);
  CHECK(tmp.entries() == std::vector<std::string>{"cartpole"});  // no temp dir left beside it

  const DemoDataset ds = DemoDataset::load(dir);
  REQUIRE(ds.episodes().size() == written.size());
  int64_t steps = 0;
  bool saw_termination = false, saw_truncation = false;
  for (size_t e = 0; e < written.size(); ++e) {
    INFO("episode " << e);
    const Episode& a = written[e];
    const Episode& b = ds.episodes()[e];
    CHECK(b.observations == a.observations);  // float32 stored as float32: exact
    CHECK(b.pixels.empty());
    CHECK(b.actions == a.actions);
    CHECK(b.rewards == a.rewards);
    CHECK(b.terminations == a.terminations);
    CHECK(b.truncations == a.truncations);
    CHECK(b.observations.size() == static_cast<size_t>(4 * (b.length() + 1)));
    steps += a.length();
    saw_termination |= a.terminations.back() == 1;
    saw_truncation |= a.truncations.back() == 1;
  }
  CHECK(saw_termination);  // the fixture exercises both ways an episode ends
  CHECK(saw_truncation);

  const DatasetMetadata& m = ds.metadata();
  CHECK(m.total_episodes == 5);
  CHECK(m.total_steps == steps);
  CHECK(ds.observation_size() == 4);
  const envs::EnvSpec expected =
      envs::make_env("CartPole-v1", {{"max_episode_steps", "40"}})->spec();
  CHECK(m.env_spec.name == "CartPole-v1");
  CHECK(m.env_spec.num_actions == 2);
  CHECK(m.env_spec.max_episode_steps == 40);
  REQUIRE(m.env_spec.reward_threshold.has_value());
  CHECK(*m.env_spec.reward_threshold == *expected.reward_threshold);
  CHECK(m.env_spec.observation_space.dtype == envs::ObsDtype::Float32);
  CHECK(m.env_spec.observation_space.shape == std::vector<int64_t>{4});
  CHECK(m.env_spec.observation_space.low == expected.observation_space.low);  // incl. -inf
  CHECK(m.env_spec.observation_space.high == expected.observation_space.high);
  CHECK(std::isinf(m.env_spec.observation_space.high[1]));

  const DatasetProvenance want = test_provenance();
  CHECK(m.provenance.dataset_id == want.dataset_id);
  CHECK(m.provenance.env_name == want.env_name);
  CHECK(m.provenance.env_params == want.env_params);
  CHECK(m.provenance.expert == want.expert);
  CHECK(m.provenance.noise == want.noise);
  CHECK(m.provenance.seed == want.seed);
  CHECK(m.provenance.expert_clean_return == want.expert_clean_return);
  CHECK(m.provenance.ilpo_version == ilpo_version());
  CHECK(m.provenance.created.size() == 20);  // 2024-05-01T12:00:00Z
  CHECK(m.provenance.created.back() == 'Z');
}

TEST_CASE("image observations round-trip as raw uint8 frames", "[data]") {
  envs::EnvSpec spec;
  spec.name = "Pixels-v0";
  spec.observation_space = {envs::ObsDtype::UInt8, {6, 5, 3}, {}, {}};
  spec.num_actions = 3;
  spec.max_episode_steps = 10;
  envs::Rng rng(9);
  std::vector<Episode> episodes(2);
  for (size_t e = 0; e < episodes.size(); ++e) {
    const int steps = 3 + static_cast<int>(e) * 4;
    for (int i = 0; i < (steps + 1) * 90; ++i)
      episodes[e].pixels.push_back(static_cast<uint8_t>(rng.uniform_int(256)));
    for (int t = 0; t < steps; ++t) {
      episodes[e].actions.push_back(rng.uniform_int(3));
      episodes[e].rewards.push_back(0.5 * t);
      episodes[e].terminations.push_back(t == steps - 1);
      episodes[e].truncations.push_back(0);
    }
  }
  TempDir tmp;
  const std::string dir = tmp / "pixels";
  DatasetWriter writer(dir, spec, false);
  for (const Episode& ep : episodes) writer.add_episode(ep);
  writer.finish({});

  const DemoDataset ds = DemoDataset::load(dir);
  REQUIRE(ds.episodes().size() == 2);
  for (size_t e = 0; e < 2; ++e) {
    CHECK(ds.episodes()[e].pixels == episodes[e].pixels);
    CHECK(ds.episodes()[e].observations.empty());
    CHECK(ds.episodes()[e].actions == episodes[e].actions);
  }
  const envs::ObservationSpace& space = ds.metadata().env_spec.observation_space;
  CHECK(space.dtype == envs::ObsDtype::UInt8);
  CHECK(space.shape == std::vector<int64_t>{6, 5, 3});
  CHECK(space.low.empty());
  CHECK(ds.metadata().provenance.env_name == "Pixels-v0");  // defaults to the spec's name
  CHECK_FALSE(ds.metadata().provenance.expert_clean_return.has_value());
}

TEST_CASE("metadata.json is Minari's layout and accepts Python's Infinity", "[data]") {
  DatasetMetadata m;
  m.env_spec = envs::make_env("CartPole-v1")->spec();
  m.total_episodes = 2;
  m.total_steps = 30;
  m.provenance = test_provenance();
  const std::string text = metadata_to_json(m);
  const nlohmann::json j = nlohmann::json::parse(text);
  for (const char* key : {"total_episodes", "total_steps", "dataset_id", "observation_space",
                          "action_space", "env_spec", "provenance", "data_format"})
    CHECK(j.contains(key));
  REQUIRE(j["observation_space"].is_string());  // Minari stores spaces as JSON strings
  CHECK(j["observation_space"].get<std::string>().find("-Infinity") != std::string::npos);
  CHECK(j["action_space"].get<std::string>().find("\"n\": 2") != std::string::npos);

  const DatasetMetadata back = metadata_from_json(text, "m.json");
  CHECK(back.env_spec.observation_space.low == m.env_spec.observation_space.low);
  CHECK(back.env_spec.max_episode_steps == m.env_spec.max_episode_steps);
  CHECK(back.provenance.env_params == m.provenance.env_params);

  // Spaces given as objects, with bounds as Python's json writes them, also load.
  nlohmann::json obj = j;
  obj["observation_space"] = nlohmann::json::parse(
      R"({"type": "Box", "dtype": "float32", "shape": [2], "low": [-1.5, "-inf"], "high": 2})");
  std::string patched = obj.dump();
  const std::string quoted = "\"-inf\"";
  patched.replace(patched.find(quoted), quoted.size(), "-Infinity");
  const DatasetMetadata loose = metadata_from_json(patched, "m.json");
  CHECK(loose.env_spec.observation_space.low[0] == -1.5f);
  CHECK(loose.env_spec.observation_space.low[1] == -std::numeric_limits<float>::infinity());
  CHECK(loose.env_spec.observation_space.high == std::vector<float>{2.0f, 2.0f});

  CHECK_THROWS_WITH(metadata_from_json("{\"total_episodes\": 1", "m.json"),
                    Catch::StartsWith("m.json: ") && Catch::Contains("not valid JSON"));
  nlohmann::json missing = j;
  missing.erase("action_space");
  CHECK_THROWS_WITH(metadata_from_json(missing.dump(), "m.json"),
                    Catch::Contains("m.json") && Catch::Contains("action_space"));
}

// What Farama's Minari needs from metadata.json, as its own reader (0.5.3) deserialises it, and
// the Minari layouts ilpo reads. check_minari_layout.py re-states Minari's rules with h5py and
// numpy only; tests/data_layer/real_minari_test.py runs Minari itself where it is available.
#include <catch2/catch.hpp>
#include <fstream>
#include <tuple>

#include "ilpo/data/collect.h"
#include "ilpo/data/metadata_json.h"
#include "test_support.h"

using namespace ilpo;
using namespace ilpo::data;
using namespace ilpo::data::testing;
using Catch::Contains;
using nlohmann::json;

namespace {

DatasetMetadata metadata_for(const std::string& env, const envs::EnvParams& params) {
  DatasetMetadata m;
  m.env_spec = envs::make_env(env, params)->spec();
  m.total_episodes = 1;
  m.total_steps = 10;
  m.provenance.dataset_id = "ilpo/test-v0";
  m.provenance.env_name = env;
  m.provenance.env_params = params;
  return m;
}

json written(const DatasetMetadata& m) {
  return json::parse(metadata_to_json(m));
}

/// A space or env spec as Minari reads it: json.loads of the stored string (Python's Infinity
/// tokens quoted first, which nlohmann cannot read bare).
json document(const json& root, const std::string& key) {
  std::string text = root.at(key).get<std::string>();
  for (const std::string token : {"-Infinity", "Infinity"})
    for (size_t at = text.find(" " + token); at != std::string::npos;
         at = text.find(" " + token, at + token.size() + 3))
      text.replace(at + 1, token.size(), "\"" + token + "\"");
  return json::parse(text);
}

/// The shape np.array(value) gives a nested list (of equal-length lists).
std::vector<int64_t> array_shape(const json& value) {
  std::vector<int64_t> shape;
  const json* v = &value;
  while (v->is_array()) {
    shape.push_back(static_cast<int64_t>(v->size()));
    if (v->empty()) break;
    v = &(*v)[0];
  }
  return shape;
}

}  // namespace

TEST_CASE("dataset ids follow Minari's parse_dataset_id", "[data][minari]") {
  for (const char* good : {"ilpo/cartpole-scripted-noise25-seed0-v0", "cartpole-v3",
                           "mujoco/halfcheetah/expert-v0", "D4RL/door/human-v2", "a_b/c-d_e-v10"})
    CHECK(is_minari_dataset_id(good));
  // Dots, no version (parse_dataset_id calls int() on it), an empty name, a one-letter namespace.
  for (const char* bad : {"ilpo/CartPole-v1/scripted-noise0.25-seed0", "ilpo/cartpole", "ilpo/-v0",
                          "", "x/cartpole-v0", "ilpo/cart pole-v0", "/cartpole-v0"})
    CHECK_FALSE(is_minari_dataset_id(bad));

  CHECK(minari_dataset_id("CartPole-v1", "scripted", 0.25, 0) ==
        "ilpo/cartpole-scripted-noise25-seed0-v0");
  CHECK(minari_dataset_id("MountainCar-v0", "scripted", 0.125, 3) ==
        "ilpo/mountaincar-scripted-noise12p5-seed3-v0");
  CHECK(minari_dataset_id("CoinRun", "planner", 0.0, 12345678901234ULL) ==
        "ilpo/coinrun-planner-noise0-seed12345678901234-v0");
  for (const auto& env : envs::env_registry().names())
    CHECK(is_minari_dataset_id(minari_dataset_id(env, "scripted", 0.3, 1)));
}

TEST_CASE("metadata.json holds the keys Minari's loader reads", "[data][minari]") {
  DatasetMetadata m = metadata_for("CartPole-v1", {});
  m.provenance.authors = {"A. Person"};
  m.provenance.algorithm_name = "scripted expert";
  m.provenance.code_permalink = "https://example.org/ilpo";
  m.provenance.expert_clean_return = 500.0;
  m.provenance.clean_episodes = 20;
  m.provenance.random_return = 22.5;
  m.provenance.random_episodes = 20;
  const json j = written(m);
  // MinariStorage.read, MinariDataset.__init__, get_normalized_score.
  CHECK(j.at("minari_version") == kMinariFormatVersion);
  CHECK(j.at("data_format") == "hdf5");
  CHECK(j.at("jpeg_encoding") == false);
  CHECK(j.at("dataset_id") == "ilpo/test-v0");
  CHECK(j.at("ref_min_score") == 22.5);
  CHECK(j.at("ref_max_score") == 500.0);
  CHECK(j.at("num_episodes_average_score") == 20);
  CHECK(j.at("author") == json::array({"A. Person"}));  // Minari stores its set as a list
  CHECK(j.at("algorithm_name") == "scripted expert");
  CHECK(j.at("code_permalink") == "https://example.org/ilpo");
  for (const char* key : {"observation_space", "action_space", "env_spec"})
    CHECK(j.at(key).is_string());  // MinariStorage.read asserts isinstance(..., str)
  CHECK(j.at("action_space") == R"({"type": "Discrete", "dtype": "int64", "start": 0, "n": 2})");

  // Without both reference returns there are no reference scores.
  m.provenance.random_return.reset();
  CHECK_FALSE(written(m).contains("ref_min_score"));
  CHECK_FALSE(written(m).contains("ref_max_score"));

  // The fields come back.
  m.provenance.random_return = 22.5;
  const DatasetMetadata back = metadata_from_json(metadata_to_json(m), "m.json");
  CHECK(back.provenance.authors == m.provenance.authors);
  CHECK(back.provenance.algorithm_name == m.provenance.algorithm_name);
  CHECK(back.provenance.code_permalink == m.provenance.code_permalink);
  CHECK(back.provenance.random_return == 22.5);
  CHECK(back.provenance.random_episodes == 20);
  CHECK(back.provenance.clean_episodes == 20);
}

TEST_CASE("Box bounds are full arrays of the space's shape, as Minari builds them",
          "[data][minari]") {
  // _deserialize_box: np.array(space["low"], dtype) must have the space's shape for Gymnasium.
  SECTION("vectors, with Python's Infinity") {
    const json space = document(written(metadata_for("CartPole-v1", {})), "observation_space");
    CHECK(space.at("shape") == json::array({4}));
    CHECK(array_shape(space.at("low")) == std::vector<int64_t>{4});
    CHECK(space.at("low")[1] == "-Infinity");
    CHECK(space.at("high")[3] == "Infinity");
    CHECK(space.at("low")[0].get<double>() == static_cast<double>(-4.8f));  // float32's value
  }
  SECTION("images: every low 0, every high 255") {
    const json space =
        document(written(metadata_for("CoinRun", {{"resolution", "64"}})), "observation_space");
    CHECK(space.at("dtype") == "uint8");
    CHECK(array_shape(space.at("low")) == std::vector<int64_t>{64, 64, 3});
    CHECK(array_shape(space.at("high")) == std::vector<int64_t>{64, 64, 3});
    CHECK(space.at("low")[63][63][2] == 0);
    CHECK(space.at("high")[0][17][1] == 255);
    CHECK(space.at("low").dump().find_first_not_of("[], 0") == std::string::npos);
  }
}

TEST_CASE("classic control names Gymnasium's entry points with typed kwargs", "[data][minari]") {
  auto spec_of = [](const std::string& env, const envs::EnvParams& params) {
    return document(written(metadata_for(env, params)), "env_spec");
  };
  const json fields = json::array({"additional_wrappers", "disable_env_checker", "entry_point",
                                   "id", "kwargs", "max_episode_steps", "nondeterministic",
                                   "order_enforce", "reward_threshold", "vector_entry_point"});
  SECTION("CartPole, with an overridden time limit and Sutton & Barto's reward") {
    const json s =
        spec_of("CartPole-v1", {{"max_episode_steps", "40"}, {"sutton_barto_reward", "1"}});
    json keys = json::array();
    for (const auto& item : s.items()) keys.push_back(item.key());
    CHECK(keys == fields);  // exactly Gymnasium's EnvSpec fields
    CHECK(s.at("id") == "CartPole-v1");
    CHECK(s.at("entry_point") == "gymnasium.envs.classic_control.cartpole:CartPoleEnv");
    CHECK(s.at("vector_entry_point") ==
          "gymnasium.envs.classic_control.cartpole:CartPoleVectorEnv");
    CHECK(s.at("max_episode_steps") == 40);                          // not in kwargs
    CHECK(s.at("kwargs") == json({{"sutton_barto_reward", true}}));  // a boolean, not "1"
    CHECK(s.at("reward_threshold") == 475.0);
  }
  SECTION("Acrobot and MountainCar") {
    CHECK(spec_of("Acrobot-v1", {}).at("entry_point") ==
          "gymnasium.envs.classic_control.acrobot:AcrobotEnv");
    // Gymnasium's defaults, given explicitly, are still Gymnasium's environment.
    const json book = spec_of("Acrobot-v1", {{"dynamics", "book"}, {"torque_noise_max", "0.0"}});
    CHECK(book.at("entry_point") == "gymnasium.envs.classic_control.acrobot:AcrobotEnv");
    CHECK(book.at("kwargs") == json::object());
    const json car = spec_of("MountainCar-v0", {{"max_episode_steps", "300"}});
    CHECK(car.at("entry_point") == "gymnasium.envs.classic_control.mountain_car:MountainCarEnv");
    CHECK(car.at("max_episode_steps") == 300);
    CHECK(car.at("kwargs") == json::object());
    CHECK(car.at("vector_entry_point").is_null());
  }
  SECTION("settings Gymnasium's constructor cannot take, and CoinRun, name ilpo") {
    const json nips = spec_of("Acrobot-v1", {{"dynamics", "nips"}, {"torque_noise_max", "0.5"}});
    CHECK(nips.at("entry_point") == "ilpo:Acrobot-v1");
    CHECK(nips.at("kwargs") == json({{"dynamics", "nips"}, {"torque_noise_max", 0.5}}));
    const json coinrun =
        spec_of("CoinRun",
                {{"resolution", "64"}, {"paint_velocity", "false"}, {"max_episode_steps", "200"}});
    CHECK(coinrun.at("entry_point") == "ilpo:CoinRun");
    CHECK(coinrun.at("max_episode_steps") == 200);
    CHECK(coinrun.at("kwargs") == json({{"resolution", 64}, {"paint_velocity", false}}));
  }
}

TEST_CASE("metadata in the forms ilpo wrote before still reads", "[data][minari]") {
  // Scalar image bounds, string kwargs, an "ilpo:" entry point, an id with slashes and dots,
  // no minari_version or jpeg_encoding: datasets in existing demo caches.
  const std::string old = R"({"total_episodes": 2, "total_steps": 30, "data_format": "hdf5",
    "dataset_id": "ilpo/CoinRun/planner-noise0.25-seed0",
    "observation_space": "{\"type\": \"Box\", \"dtype\": \"uint8\", \"shape\": [64, 64, 3], \"low\": 0, \"high\": 255}",
    "action_space": "{\"type\": \"Discrete\", \"dtype\": \"int64\", \"start\": 0, \"n\": 7}",
    "env_spec": "{\"id\": \"CoinRun\", \"entry_point\": \"ilpo:CoinRun\", \"reward_threshold\": null, \"nondeterministic\": false, \"max_episode_steps\": 1000, \"order_enforce\": true, \"disable_env_checker\": false, \"kwargs\": {\"paint_velocity\": \"false\", \"resolution\": \"64\"}, \"additional_wrappers\": [], \"vector_entry_point\": null}",
    "provenance": {"env_name": "CoinRun", "env_params": {"paint_velocity": "false", "resolution": "64"},
      "expert": "planner", "noise": 0.25, "seed": 0, "expert_clean_return": 10.0,
      "ilpo_version": "0.1.0", "created": "2026-12-01T00:00:00Z"}})";
  const DatasetMetadata m = metadata_from_json(old, "old.json");
  CHECK(m.provenance.dataset_id == "ilpo/CoinRun/planner-noise0.25-seed0");
  CHECK(m.env_spec.name == "CoinRun");
  CHECK(m.env_spec.observation_space.shape == std::vector<int64_t>{64, 64, 3});
  CHECK(m.env_spec.num_actions == 7);
  CHECK(m.provenance.env_params ==
        envs::EnvParams{{"paint_velocity", "false"}, {"resolution", "64"}});
  CHECK(m.provenance.expert_clean_return == 10.0);
  CHECK_FALSE(m.provenance.random_return.has_value());

  // Typed kwargs (the new form) read as the same parameter text.
  // Typed kwargs are read from env_spec when there is no provenance.
  DatasetMetadata fresh =
      metadata_for("CoinRun", {{"resolution", "64"}, {"paint_velocity", "false"}});
  json j = written(fresh);
  j.erase("provenance");
  CHECK(metadata_from_json(j.dump(), "new.json").provenance.env_params ==
        envs::EnvParams{{"paint_velocity", "false"}, {"resolution", "64"}});
}

TEST_CASE("Minari's own layouts load: its writer's metadata, float64, no env_spec",
          "[data][minari][python]") {
  if (!python_has("h5py, numpy"))
    ILPO_SKIP(test_python() << " cannot import h5py and numpy (python3-h5py, python3-numpy)");
  TempDir tmp;
  auto make = [&](const std::string& mode) {
    const std::string dir = tmp / mode;
    const ScriptResult made = run_python("write_minari_dataset.py", {dir, mode});
    INFO(made.output);
    REQUIRE(made.status == 0);
    return dir;
  };
  SECTION("metadata exactly as Minari's writer leaves it") {
    const DemoDataset ds = DemoDataset::load(make("minari"));
    const DatasetProvenance& p = ds.metadata().provenance;
    CHECK(p.dataset_id == "toy/minari-written-v3");
    CHECK(p.authors == std::vector<std::string>{"A. Person", "B. Person"});
    CHECK(p.expert_clean_return == 30.5);  // ref_max_score, without ilpo's provenance
    CHECK(p.random_return == 4.25);
    CHECK(p.env_params == envs::EnvParams{{"sutton_barto_reward", "false"}});
    CHECK(ds.metadata().env_spec.name == "Toy-v0");
    CHECK(ds.episodes().size() == 3);
  }
  SECTION("float64 observations are converted to float32") {
    const DemoDataset ds = DemoDataset::load(make("float64"));
    CHECK(ds.metadata().stored_observation_dtype == "float64");
    CHECK(ds.metadata().env_spec.observation_space.dtype == envs::ObsDtype::Float32);
    const Episode& ep = ds.episodes()[1];
    CHECK(ep.observations[3 * 2 + 1] == static_cast<float>(1 + 0.25 * 2 + 0.01));
  }
  SECTION("no env_spec: the name is left empty for the runner to decide") {
    const DemoDataset ds = DemoDataset::load(make("no_env_spec"));
    CHECK(ds.metadata().env_spec.name.empty());
    CHECK(ds.metadata().env_spec.max_episode_steps == 0);
    CHECK(ds.episodes().size() == 3);
  }
}

TEST_CASE("datasets of all four environments pass Minari's rules", "[data][minari][python]") {
  if (!python_has("h5py, numpy"))
    ILPO_SKIP(test_python() << " cannot import h5py and numpy (python3-h5py, python3-numpy)");
  TempDir tmp;
  CollectOptions options;
  options.steps = 150;
  options.clean_eval_episodes = 2;
  options.random_eval_episodes = 2;
  const std::vector<std::tuple<std::string, std::string, envs::EnvParams>> cases = {
      {"CartPole-v1", "scripted", {{"max_episode_steps", "60"}}},
      {"Acrobot-v1", "scripted", {}},
      {"MountainCar-v0", "scripted", {}},
      {"CoinRun", "planner", {{"resolution", "64"}, {"max_episode_steps", "60"}}}};
  for (const auto& [env, expert, params] : cases) {
    INFO(env);
    const std::string dir = tmp / env;
    const CollectSummary s = collect_demonstrations(env, params, expert, options, dir, false);
    const ScriptResult r = run_python("check_minari_layout.py", {dir});
    INFO(r.output);
    CHECK(r.status == 0);
    const json meta = json::parse(std::ifstream(metadata_path(dir)));
    CHECK(meta.at("dataset_id") == s.dataset_id);
    CHECK(meta.at("ref_min_score") == s.random_return);
    CHECK(meta.at("ref_max_score") == s.clean_return);
  }
}

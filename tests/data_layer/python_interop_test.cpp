// Interoperability with Python tooling through real h5py: our files have Minari's layout, and
// files that h5py writes in that layout load here.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "test_support.h"

using namespace ilpo;
using namespace ilpo::data;
using namespace ilpo::data::testing;

TEST_CASE("h5py reads our datasets as Minari's layout", "[data][python]") {
  if (!python_has("h5py, numpy"))
    ILPO_SKIP(test_python() << " cannot import h5py and numpy (python3-h5py, python3-numpy)");
  TempDir tmp;

  SECTION("float observations from a CartPole rollout") {
    const std::string dir = tmp / "cartpole";
    const std::vector<Episode> eps = write_cartpole_dataset(dir, 4);
    const ScriptResult r = run_python("check_minari_layout.py", {dir});
    INFO(r.output);
    REQUIRE(r.status == 0);
    const auto sums = nlohmann::json::parse(r.output);
    double obs_sum = 0.0, reward_sum = 0.0;
    int64_t action_sum = 0, steps = 0, terminations = 0, truncations = 0;
    for (const Episode& ep : eps) {
      for (float v : ep.observations) obs_sum += v;
      for (double v : ep.rewards) reward_sum += v;
      for (int64_t a : ep.actions) action_sum += a;
      for (size_t t = 0; t < ep.actions.size(); ++t) {
        terminations += ep.terminations[t];
        truncations += ep.truncations[t];
      }
      steps += ep.length();
    }
    CHECK(sums["episodes"] == 4);
    CHECK(sums["steps"] == steps);
    CHECK(sums["action_sum"] == action_sum);
    CHECK(sums["terminations"] == terminations);
    CHECK(sums["truncations"] == truncations);
    CHECK(sums["obs_sum"].get<double>() == Approx(obs_sum).epsilon(1e-9));
    CHECK(sums["reward_sum"].get<double>() == Approx(reward_sum));
  }

  SECTION("image observations are chunked per frame and gzip-compressed") {
    envs::EnvSpec spec;
    spec.name = "Pixels-v0";
    spec.observation_space = {envs::ObsDtype::UInt8, {4, 3, 3}, {}, {}};
    spec.num_actions = 2;
    spec.max_episode_steps = 5;
    Episode ep;
    ep.pixels.resize(4 * 36);
    for (size_t i = 0; i < ep.pixels.size(); ++i) ep.pixels[i] = static_cast<uint8_t>(i * 7);
    ep.actions = {0, 1, 1};
    ep.rewards = {1, 2, 3};
    ep.terminations = {0, 0, 1};
    ep.truncations = {0, 0, 0};
    const std::string dir = tmp / "pixels";
    DatasetWriter writer(dir, spec, false);
    writer.add_episode(ep);
    writer.finish({});
    const ScriptResult r = run_python("check_minari_layout.py", {dir});
    INFO(r.output);
    REQUIRE(r.status == 0);
    double pixel_sum = 0;
    for (uint8_t p : ep.pixels) pixel_sum += p;
    CHECK(nlohmann::json::parse(r.output)["obs_sum"].get<double>() == pixel_sum);
  }
}

TEST_CASE("datasets written by h5py in Minari's layout load here", "[data][python]") {
  if (!python_has("h5py, numpy"))
    ILPO_SKIP(test_python() << " cannot import h5py and numpy (python3-h5py, python3-numpy)");
  TempDir tmp;
  const std::string dir = tmp / "py";
  const ScriptResult made = run_python("write_minari_dataset.py", {dir});
  INFO(made.output);
  REQUIRE(made.status == 0);

  const DemoDataset ds = DemoDataset::load(dir);
  const DatasetMetadata& m = ds.metadata();
  CHECK(m.total_episodes == 3);
  CHECK(m.total_steps == 5 + 7 + 9);
  CHECK(m.provenance.dataset_id == "toy/python-v0");
  CHECK(m.env_spec.name == "Toy-v0");
  CHECK(m.provenance.env_name == "Toy-v0");
  CHECK(m.env_spec.max_episode_steps == 9);
  CHECK(m.env_spec.reward_threshold == 12.5);
  CHECK(m.env_spec.num_actions == 2);
  CHECK(m.provenance.env_params == envs::EnvParams{{"size", "3"}, {"mode", "easy"}});
  const float inf = std::numeric_limits<float>::infinity();
  CHECK(m.env_spec.observation_space.low == std::vector<float>{-inf, -10.0f, 0.0f});
  CHECK(m.env_spec.observation_space.high == std::vector<float>{inf, 10.0f, 1.5f});
  CHECK(m.env_spec.observation_space.shape == std::vector<int64_t>{3});

  REQUIRE(ds.episodes().size() == 3);
  for (int e = 0; e < 3; ++e) {
    INFO("episode " << e);
    const Episode& ep = ds.episodes()[static_cast<size_t>(e)];
    const int steps = 5 + 2 * e;
    REQUIRE(ep.length() == steps);
    REQUIRE(ep.observations.size() == static_cast<size_t>(3 * (steps + 1)));
    for (int t = 0; t <= steps; ++t)
      for (int d = 0; d < 3; ++d)
        CHECK(ep.observations[static_cast<size_t>(3 * t + d)] ==
              static_cast<float>(e + 0.25 * t + 0.01 * d));
    for (int t = 0; t < steps; ++t) {
      CHECK(ep.actions[static_cast<size_t>(t)] == (t + e) % 2);
      CHECK(ep.rewards[static_cast<size_t>(t)] == 1.0 + 0.5 * t);
      const bool last = t == steps - 1;
      CHECK(ep.terminations[static_cast<size_t>(t)] == (last && e % 2 == 0 ? 1 : 0));
      CHECK(ep.truncations[static_cast<size_t>(t)] == (last && e % 2 == 1 ? 1 : 0));
    }
  }
}

TEST_CASE("float16 and float64 arrays under float32 metadata load converted, with a warning",
          "[data][python]") {
  if (!python_has("h5py, numpy"))
    ILPO_SKIP(test_python() << " cannot import h5py and numpy (python3-h5py, python3-numpy)");
  TempDir tmp;
  for (const std::string dtype : {"float16", "float64"}) {
    INFO(dtype);
    const std::string dir = tmp / dtype;
    const std::vector<Episode> eps = write_cartpole_dataset(dir, 3);
    const ScriptResult r = run_python("retype_observations.py", {dir, dtype});
    INFO(r.output);
    REQUIRE(r.status == 0);
    const DemoDataset ds = DemoDataset::load(dir);
    REQUIRE(ds.episodes().size() == eps.size());
    const double tolerance = dtype == "float16" ? 1e-2 : 0.0;  // float16 keeps 11 bits
    for (size_t e = 0; e < eps.size(); ++e)
      for (size_t i = 0; i < eps[e].observations.size(); ++i)
        CHECK(std::abs(ds.episodes()[e].observations[i] - eps[e].observations[i]) <=
              tolerance * (1.0 + std::abs(eps[e].observations[i])));
    // The same load through the command line says what it converted.
    if (!std::filesystem::exists(ILPO_BINARY)) ILPO_SKIP(ILPO_BINARY " is not built");
    const std::string log = (tmp / (dtype + ".log"));
    const std::string command =
        std::string(ILPO_BINARY) + " run --set method=bc --set demos.path=" + dir +
        " --set schedule.interactions=0 --out " + (tmp / (dtype + "_out")) + " >" + log + " 2>&1";
    CHECK(std::system(command.c_str()) == 0);
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    CHECK_THAT(text.str(), Catch::Contains("observations are stored as " + dtype +
                                           " (metadata.json says float32); converted to float32"));
  }
}

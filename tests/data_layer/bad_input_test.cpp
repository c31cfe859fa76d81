// Broken datasets and bad output directories fail with one-line InputErrors that name the file,
// and failed or abandoned writes leave nothing behind.
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include "test_support.h"

using namespace ilpo;
using namespace ilpo::data;
using namespace ilpo::data::testing;
using Catch::Contains;

namespace {

void check_one_line(const std::string& message) {
  INFO(message);
  CHECK_FALSE(message.empty());
  CHECK(message.find('\n') == std::string::npos);
}

}  // namespace

TEST_CASE("missing, truncated or foreign files are reported with their path", "[data]") {
  TempDir tmp;
  const std::string dir = tmp / "ds";
  CHECK_THAT(load_error(dir), Contains(dir) && Contains("not found"));

  write_cartpole_dataset(dir);
  REQUIRE(load_error(dir).empty());

  SECTION("truncated HDF5 file") {
    const auto size = fs::file_size(hdf5_path(dir));
    fs::resize_file(hdf5_path(dir), size / 2);
    const std::string msg = load_error(dir);
    CHECK_THAT(msg, Contains(hdf5_path(dir)));
    check_one_line(msg);
  }
  SECTION("not an HDF5 file") {
    std::ofstream(hdf5_path(dir), std::ios::trunc) << "episode_0,1,2,3\n";
    CHECK_THAT(load_error(dir), Contains(hdf5_path(dir)) && Contains("not an HDF5 file"));
  }
  SECTION("missing HDF5 file") {
    fs::remove(hdf5_path(dir));
    CHECK_THAT(load_error(dir), Contains(hdf5_path(dir)) && Contains("missing"));
  }
  SECTION("missing metadata.json") {
    fs::remove(metadata_path(dir));
    CHECK_THAT(load_error(dir), Contains(metadata_path(dir)) && Contains("missing"));
  }
  SECTION("malformed metadata.json") {
    std::ofstream(metadata_path(dir), std::ios::trunc) << "{\"total_episodes\": 4,";
    const std::string msg = load_error(dir);
    CHECK_THAT(msg, Contains(metadata_path(dir)) && Contains("not valid JSON"));
    check_one_line(msg);
  }
  SECTION("metadata.json without total_steps") {
    edit_metadata(dir, [](nlohmann::json& j) { j.erase("total_steps"); });
    CHECK_THAT(load_error(dir), Contains(metadata_path(dir)) && Contains("total_steps"));
  }
  SECTION("total_episodes disagrees with the file") {
    edit_metadata(dir, [](nlohmann::json& j) { j["total_episodes"] = 5; });
    CHECK_THAT(load_error(dir), Contains(metadata_path(dir)) && Contains("total_episodes is 5"));
  }
  SECTION("total_steps disagrees with the file") {
    edit_metadata(dir,
                  [](nlohmann::json& j) { j["total_steps"] = j["total_steps"].get<int>() + 1; });
    CHECK_THAT(load_error(dir), Contains(metadata_path(dir)) && Contains("total_steps"));
  }
  SECTION("observation shape disagrees with the metadata") {
    edit_metadata(dir, [](nlohmann::json& j) {
      j["observation_space"] = {
          {"type", "Box"}, {"dtype", "float32"}, {"shape", {5}}, {"low", -1}, {"high", 1}};
    });
    const std::string msg = load_error(dir);
    CHECK_THAT(msg, Contains(hdf5_path(dir)) && Contains("episode_0/observations has shape"));
    check_one_line(msg);
  }
  SECTION("observation dtype disagrees with the metadata") {
    edit_metadata(dir, [](nlohmann::json& j) {
      j["observation_space"] = {
          {"type", "Box"}, {"dtype", "uint8"}, {"shape", {4, 1, 1}}, {"low", 0}, {"high", 255}};
    });
    CHECK_THAT(load_error(dir), Contains(hdf5_path(dir)) && Contains("shape"));
  }
  SECTION("actions outside the action space") {
    edit_metadata(dir, [](nlohmann::json& j) {
      j["action_space"] = R"({"type": "Discrete", "dtype": "int64", "start": 0, "n": 1})";
    });
    CHECK_THAT(load_error(dir), Contains(hdf5_path(dir)) && Contains("outside the action space"));
  }
}

TEST_CASE("damaged episodes written by h5py are rejected naming the file", "[data][python]") {
  if (!python_has("h5py, numpy"))
    ILPO_SKIP(test_python() << " cannot import h5py and numpy (python3-h5py, python3-numpy)");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"missing_group", "missing group episode_1"},
      {"missing_dataset", "missing dataset episode_2/truncations"},
      {"obs_rows", "episode_2/observations has 9 rows, expected 10"},
      {"obs_dtype", "episode_2/observations has type int32, but metadata.json says float32"},
      {"nan_obs", "episode_2/observations row 3 holds NaN"},
      {"zero_length", "episode_2 is empty"},
      {"action_count", "episode_2/observations has 10 rows, expected 9"},
      {"reward_rows", "episode_2/rewards has 7 rows, expected 9"},
      {"float_actions", "episode_2/actions has type float64"},
      {"bad_flag", "episode_2/terminations[0] = 2"},
      {"nested_obs", "episode_2/observations is not a dataset"},
      {"jpeg", "JPEG-encoded frames? Minari encodes image observations by default"},
  };
  for (const auto& [mode, expected] : cases) {
    INFO("mode " << mode);
    TempDir tmp;
    const std::string dir = tmp / "py";
    const ScriptResult made = run_python("write_minari_dataset.py", {dir, mode});
    REQUIRE(made.status == 0);
    const std::string msg = load_error(dir);
    CHECK_THAT(msg, Contains(hdf5_path(dir)) && Contains(expected));
    check_one_line(msg);
  }
}

TEST_CASE("the writer refuses unsafe destinations and cleans up after itself", "[data]") {
  TempDir tmp;
  const envs::EnvSpec spec = envs::make_env("CartPole-v1")->spec();
  const std::vector<Episode> eps = rollout("CartPole-v1", {}, 2, 1.0, 5);

  SECTION("an existing directory needs overwrite") {
    const std::string dir = tmp / "ds";
    fs::create_directory(dir);
    CHECK_THROWS_MATCHES(DatasetWriter(dir, spec, false), InputError,
                         Catch::Message(dir + " exists; pass --overwrite"));
    CHECK(tmp.entries() == std::vector<std::string>{"ds"});
  }
  SECTION("overwrite never replaces a directory that is not a dataset") {
    const std::string dir = tmp / "home";
    fs::create_directory(dir);
    std::ofstream(dir + "/notes.txt") << "keep me";
    CHECK_THROWS_WITH(DatasetWriter(dir, spec, true),
                      Contains(dir) && Contains("does not look like a dataset"));
    CHECK(fs::exists(dir + "/notes.txt"));
  }
  SECTION("a parent that is a file") {
    std::ofstream(tmp / "file") << "x";
    const std::string dir = tmp / "file/ds";
    CHECK_THROWS_WITH(DatasetWriter(dir, spec, false), Contains(dir));
    CHECK(tmp.entries() == std::vector<std::string>{"file"});
  }
  SECTION("a parent without write permission") {
    if (::geteuid() == 0) {
      WARN("skipped the chmod case: root may write anywhere");
    } else {
      const std::string parent = tmp / "ro";
      fs::create_directory(parent);
      fs::permissions(parent, fs::perms::owner_read | fs::perms::owner_exec);
      CHECK_THROWS_WITH(DatasetWriter(parent + "/ds", spec, false),
                        Contains(parent) && Contains("not writable"));
    }
  }
  SECTION("an abandoned writer leaves nothing behind") {
    const std::string dir = tmp / "ds";
    {
      DatasetWriter writer(dir, spec, false);
      writer.add_episode(eps[0]);
      CHECK(fs::exists(writer.temp_dir() + "/data/main_data.hdf5"));  // streamed, not buffered
      CHECK_FALSE(fs::exists(dir));
    }
    CHECK(tmp.entries().empty());
  }
  SECTION("an invalid episode aborts the write cleanly") {
    const std::string dir = tmp / "ds";
    try {
      DatasetWriter writer(dir, spec, false);
      writer.add_episode(eps[0]);
      Episode bad = eps[1];
      bad.actions.pop_back();
      writer.add_episode(bad);
      FAIL("add_episode accepted mismatched row counts");
    } catch (const std::invalid_argument& e) {
      CHECK_THAT(e.what(), Contains("one entry per action"));
    }
    CHECK(tmp.entries().empty());
  }
  SECTION("overwrite replaces the old dataset only on finish") {
    const std::string dir = tmp / "ds";
    write_cartpole_dataset(dir, 3);
    {
      DatasetWriter writer(dir, spec, true);
      writer.add_episode(eps[0]);
    }  // abandoned: the old one stays intact
    CHECK(DemoDataset::load(dir).episodes().size() == 3);
    CHECK(tmp.entries() == std::vector<std::string>{"ds"});
    DatasetWriter writer(dir, spec, true);
    for (const Episode& ep : eps) writer.add_episode(ep);
    writer.finish({});
    CHECK(DemoDataset::load(dir).episodes().size() == 2);
    CHECK(tmp.entries() == std::vector<std::string>{"ds"});
  }
}

#pragma once
// Helpers shared by the data-layer tests: temp dirs, real env rollouts, Python/h5py scripts.

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "envs/experts/expert.h"
#include "base/input_error.h"
#include "envs/random.h"
#include "envs/registry.h"
#include "ilpo/data/dataset_writer.h"
#include "ilpo/data/demo_dataset.h"
#include "test_environment.h"

namespace ilpo::data::testing {

namespace fs = std::filesystem;

/// A fresh directory under the system temp dir, deleted with its contents on destruction.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "ilpo-data-test-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  /// Names of the entries directly inside the directory (sorted).
  std::vector<std::string> entries() const { return list(path_); }
  static std::vector<std::string> list(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  fs::path path_;
};

/// Plays `episodes` episodes of `env_name`; with `random_prob` the action is uniformly random,
/// else the scripted expert's. Episode k is reset with seed `seed + k`.
inline std::vector<Episode> rollout(const std::string& env_name, const envs::EnvParams& params,
                                    int episodes, double random_prob, uint64_t seed) {
  auto env = envs::make_env(env_name, params);
  auto expert = envs::make_expert("scripted", env->spec());
  envs::Rng rng(seed + 77);
  std::vector<Episode> out;
  for (int k = 0; k < episodes; ++k) {
    Episode ep;
    envs::Observation obs = env->reset(seed + static_cast<uint64_t>(k));
    ep.observations = obs.values;
    while (true) {
      int a = expert->act(*env, obs);
      if (rng.bernoulli(random_prob)) a = rng.uniform_int(env->spec().num_actions);
      envs::StepResult r = env->step(a);
      ep.actions.push_back(a);
      ep.rewards.push_back(r.reward);
      ep.terminations.push_back(r.terminated);
      ep.truncations.push_back(r.truncated);
      ep.observations.insert(ep.observations.end(), r.observation.values.begin(),
                             r.observation.values.end());
      if (r.terminated || r.truncated) break;
      obs = r.observation;
    }
    out.push_back(std::move(ep));
  }
  return out;
}

inline DatasetProvenance test_provenance() {
  DatasetProvenance p;
  p.dataset_id = "ilpo/cartpole-test-v0";
  p.env_name = "CartPole-v1";
  p.env_params = {{"max_episode_steps", "40"}};
  p.expert = "scripted";
  p.noise = 0.5;
  p.seed = 12345678901234ULL;
  p.expert_clean_return = 40.0;
  return p;
}

/// Writes a small CartPole-v1 dataset (time limit 40) to `dir`.
inline std::vector<Episode> write_cartpole_dataset(const std::string& dir, int episodes = 4) {
  const envs::EnvParams params{{"max_episode_steps", "40"}};
  auto env = envs::make_env("CartPole-v1", params);
  // Random episodes end by termination, mostly-expert ones by the time limit.
  std::vector<Episode> eps = rollout("CartPole-v1", params, episodes / 2, 1.0, 3);
  for (Episode& ep : rollout("CartPole-v1", params, episodes - episodes / 2, 0.2, 100))
    eps.push_back(std::move(ep));
  DatasetWriter writer(dir, env->spec(), false);
  for (const Episode& ep : eps) writer.add_episode(ep);
  writer.finish(test_provenance());
  return eps;
}

inline std::string metadata_path(const std::string& dir) {
  return dir + "/data/metadata.json";
}
inline std::string hdf5_path(const std::string& dir) {
  return dir + "/data/main_data.hdf5";
}

/// Rewrites metadata.json through `edit`.
inline void edit_metadata(const std::string& dir,
                          const std::function<void(nlohmann::json&)>& edit) {
  std::ifstream in(metadata_path(dir));
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json j = nlohmann::json::parse(text.str());
  edit(j);
  std::ofstream(metadata_path(dir), std::ios::trunc) << j.dump(2);
}

/// The message of the ilpo::InputError that `load` throws ("" when it does not throw).
inline std::string load_error(const std::string& dir) {
  try {
    DemoDataset::load(dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// ---- Python with h5py --------------------------------------------------------------------

inline std::string script_path(const std::string& name) {
  return std::string(ILPO_TEST_DATA_DIR) + "/../data_layer/" + name;
}

inline std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

struct ScriptResult {
  int status = -1;
  std::string output;
};

/// Runs a script of tests/data_layer with test_python(); stdout and stderr are captured.
inline ScriptResult run_python(const std::string& script, const std::vector<std::string>& args) {
  const std::string log =
      (fs::temp_directory_path() / ("ilpo-py-" + std::to_string(::getpid()) + ".log")).string();
  std::string command = test_python() + " " + shell_quote(script_path(script));
  for (const auto& a : args) command += " " + shell_quote(a);
  command += " >" + shell_quote(log) + " 2>&1";
  ScriptResult result;
  result.status = std::system(command.c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  result.output = text.str();
  std::remove(log.c_str());
  return result;
}

}  // namespace ilpo::data::testing

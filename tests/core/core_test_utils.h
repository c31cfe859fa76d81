#pragma once
// What the core tests share: demonstrations made here rather than read from a dataset (so the
// tests depend on nothing but envs/), a temporary directory, small lookups, and gradients by
// parameter name.

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <torch/torch.h>
#include <catch2/catch.hpp>

#include "envs/random.h"
#include "envs/registry.h"
#include "ilpo/data/transitions.h"
#include "ilpo/methods/method.h"
#include "ilpo/nets/latent_model.h"

namespace ilpo::test {

/// A fresh directory under the system's temporary directory, removed with everything in it.
class TempDir {
 public:
  TempDir() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "ilpo-core-test-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed for " + pattern);
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

inline envs::EnvSpec cartpole_spec() {
  return envs::make_env("CartPole-v1")->spec();
}

/// The value of the metric called `name`; fails the test when there is none.
inline double metric(const std::vector<methods::Metric>& metrics, const std::string& name) {
  for (const auto& m : metrics)
    if (m.name == name) return m.value;
  FAIL("no metric " << name);
  return 0.0;
}

inline int64_t parameter_count(torch::nn::Module& module) {
  int64_t n = 0;
  for (const auto& p : module.parameters()) n += p.numel();
  return n;
}

/// CartPole-v1 under the scripted controller a = 1 if 3*theta + theta_dot > 0, with a fraction
/// `noise` of uniformly random actions.

inline data::Transitions cartpole_demos(int64_t transitions, double noise, uint64_t seed) {
  auto env = envs::make_env("CartPole-v1");
  envs::Rng rng(seed ^ 0x5eedULL);
  std::vector<float> s, s2;
  std::vector<int64_t> a;
  std::vector<float> r;
  envs::Observation obs = env->reset(seed);
  envs::StepResult result;
  uint64_t episode = 0;
  while (static_cast<int64_t>(a.size()) < transitions) {
    const auto& v = obs.values;
    int action = 3.0f * v[2] + v[3] > 0.0f ? 1 : 0;
    if (rng.bernoulli(noise)) action = rng.uniform_int(2);
    env->step(action, result);
    s.insert(s.end(), v.begin(), v.end());
    s2.insert(s2.end(), result.observation.values.begin(), result.observation.values.end());
    a.push_back(action);
    r.push_back(static_cast<float>(result.reward));
    if (result.terminated || result.truncated)
      obs = env->reset(seed + 1000003ULL * ++episode);
    else
      obs = result.observation;
  }
  const int64_t n = static_cast<int64_t>(a.size());
  data::Transitions t;
  t.states = torch::from_blob(s.data(), {n, 4}, torch::kFloat32).clone();
  t.next_states = torch::from_blob(s2.data(), {n, 4}, torch::kFloat32).clone();
  t.actions = torch::from_blob(a.data(), {n}, torch::kInt64).clone();
  t.rewards = torch::from_blob(r.data(), {n}, torch::kFloat32).clone();
  return t;
}

/// Every parameter's gradient of `loss` by name (zeros where none reaches it), for comparing two
/// formulations of the same loss.
inline std::map<std::string, torch::Tensor> gradients_by_name(nets::LatentModel& model,
                                                              const torch::Tensor& loss) {
  model->zero_grad();
  loss.backward();
  std::map<std::string, torch::Tensor> g;
  for (const auto& p : model->named_parameters())
    g[p.key()] =
        p.value().grad().defined() ? p.value().grad().clone() : torch::zeros_like(p.value());
  return g;
}

// max |a - b| over every parameter (or its gradient), relative to the largest |a|.
inline double largest_relative_difference(torch::nn::Module& a, torch::nn::Module& b,
                                          bool gradients) {
  double diff = 0.0, scale = 0.0;
  const auto pa = a.named_parameters(), pb = b.named_parameters();
  REQUIRE(pa.size() == pb.size());
  for (const auto& p : pa) {
    const torch::Tensor x = gradients ? p.value().grad() : p.value();
    const torch::Tensor y = gradients ? pb[p.key()].grad() : pb[p.key()];
    REQUIRE(x.defined());
    REQUIRE(y.defined());
    diff = std::max(diff, (x - y).abs().max().item<double>());
    scale = std::max(scale, x.abs().max().item<double>());
  }
  return diff / scale;
}

}  // namespace ilpo::test

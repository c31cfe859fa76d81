#include <catch2/catch.hpp>

#include "envs/random.h"
#include "envs/registry.h"
#include "envs/vector_env.h"

using namespace ilpo::envs;

namespace {
VectorEnv::Factory factory(const std::string& name) {
  return [name] { return make_env(name); };
}
}  // namespace

TEST_CASE("copy i of a vector env follows the single env seeded seed + i, with auto-reset",
          "[envs][vector]") {
  const int n = 4;
  VectorEnv vec(factory("CartPole-v1"), {n, 1});
  vec.reset(100);
  std::vector<std::unique_ptr<Env>> singles;
  std::vector<Observation> obs(n);
  for (int i = 0; i < n; ++i) {
    singles.push_back(make_env("CartPole-v1"));
    obs[i] = singles[i]->reset(100 + i);
  }
  Rng rng(5);
  std::vector<int> actions(n);
  StepResult r;
  int episodes_ended = 0;
  for (int t = 0; t < 300; ++t) {
    for (int i = 0; i < n; ++i) actions[i] = rng.uniform_int(2);
    vec.step(actions);
    for (int i = 0; i < n; ++i) {
      singles[i]->step(actions[i], r);
      CHECK(vec.rewards()[i] == r.reward);
      CHECK(static_cast<bool>(vec.terminated()[i]) == r.terminated);
      if (r.terminated || r.truncated) {
        ++episodes_ended;
        CHECK(vec.final_observation(i).values == r.observation.values);
        CHECK(vec.episode_length(i) == singles[i]->elapsed_steps());
        r.observation = singles[i]->reset(std::nullopt);
      }
      const float* row = vec.observations().values.data() + 4 * i;
      CHECK(std::vector<float>(row, row + 4) == r.observation.values);
    }
  }
  CHECK(episodes_ended > 5);
}

TEST_CASE("worker threads do not change a vector env's results", "[envs][vector]") {
  VectorEnv one(factory("Acrobot-v1"), {7, 1});
  VectorEnv three(factory("Acrobot-v1"), {7, 3});
  one.reset(1);
  three.reset(1);
  Rng rng(9);
  std::vector<int> actions(7);
  for (int t = 0; t < 600; ++t) {
    for (auto& a : actions) a = rng.uniform_int(3);
    one.step(actions);
    three.step(actions);
    REQUIRE(one.observations().values == three.observations().values);
    REQUIRE(one.rewards() == three.rewards());
  }
}

TEST_CASE("a vector env rejects a wrong number of actions or a bad action", "[envs][vector]") {
  VectorEnv vec(factory("MountainCar-v0"), {3, 2});
  vec.reset(0);
  CHECK_THROWS(vec.step({0, 1}));
  CHECK_THROWS(vec.step({0, 1, 3}));
  CHECK_NOTHROW(vec.step({0, 1, 2}));
}

// Properties every registered environment must have (OpenSpiel-style conformance suite).
#include <catch2/catch.hpp>

#include <cmath>

#include "envs/random.h"
#include "envs/registry.h"

using namespace ilpo::envs;

namespace {
/// An observation as floats: the vector itself, or for images 48 bits of an FNV-1a hash of the
/// pixels as two exact floats (keeps image traces small).
void append_observation(const Observation& obs, std::vector<float>& trace) {
  trace.insert(trace.end(), obs.values.begin(), obs.values.end());
  if (obs.pixels.empty()) return;
  uint64_t h = 1469598103934665603ULL;
  for (uint8_t p : obs.pixels) h = (h ^ p) * 1099511628211ULL;
  trace.push_back(static_cast<float>(h & 0xFFFFFF));
  trace.push_back(static_cast<float>((h >> 24) & 0xFFFFFF));
}

std::vector<float> rollout(Env& env, uint64_t seed, int steps, uint64_t action_seed) {
  Rng actions(action_seed);
  std::vector<float> trace;
  append_observation(env.reset(seed), trace);
  StepResult r;
  for (int t = 0; t < steps; ++t) {
    env.step(actions.uniform_int(env.spec().num_actions), r);
    append_observation(r.observation, trace);
    trace.push_back(static_cast<float>(r.reward));
    if (r.terminated || r.truncated) break;
  }
  return trace;
}

/// Vectors: every value within the declared bounds. Images: exactly H*W*C bytes (every byte is
/// within [0, 255] by its type).
bool inside(const ObservationSpace& space, const Observation& obs) {
  if (space.dtype == ObsDtype::UInt8)
    return obs.values.empty() && static_cast<int64_t>(obs.pixels.size()) == space.size();
  const std::vector<float>& v = obs.values;
  if (static_cast<int64_t>(v.size()) != space.size() || !obs.pixels.empty()) return false;
  for (size_t i = 0; i < v.size(); ++i)
    if (!(v[i] >= space.low[i] - 1e-6f && v[i] <= space.high[i] + 1e-6f) || std::isnan(v[i]))
      return false;
  return true;
}
}  // namespace

TEST_CASE("every registered environment conforms", "[envs][conformance]") {
  const std::string name = GENERATE(from_range(env_registry().names()));
  INFO(name);
  auto env = make_env(name);
  const EnvSpec& spec = env->spec();

  SECTION("the spec is complete and reset matches it") {
    CHECK(spec.name == name);
    CHECK(spec.num_actions >= 2);
    CHECK(spec.max_episode_steps > 0);
    const Observation obs = env->reset(0);
    if (spec.observation_space.dtype == ObsDtype::Float32) {
      CHECK(static_cast<int64_t>(obs.values.size()) == spec.observation_space.size());
      CHECK(obs.pixels.empty());
    } else {
      REQUIRE(spec.observation_space.dtype == ObsDtype::UInt8);
      REQUIRE(spec.observation_space.shape.size() == 3);  // H, W, C
      CHECK(static_cast<int64_t>(obs.pixels.size()) == spec.observation_space.size());
      CHECK(obs.values.empty());
    }
    CHECK(inside(spec.observation_space, obs));
  }
  SECTION("same seed, same trajectory; different seeds differ") {
    auto other = make_env(name);
    CHECK(rollout(*env, 7, 100, 1) == rollout(*other, 7, 100, 1));
    CHECK(rollout(*env, 7, 100, 1) != rollout(*other, 8, 100, 1));
  }
  SECTION("a clone continues exactly like the original") {
    env->reset(3);
    StepResult a, b;
    env->step(0, a);
    auto copy = env->clone();
    for (int t = 0; t < 20 && !a.terminated && !a.truncated; ++t) {
      env->step(t % spec.num_actions, a);
      copy->step(t % spec.num_actions, b);
      CHECK(a.observation.values == b.observation.values);
      CHECK(a.observation.pixels == b.observation.pixels);
      CHECK(a.reward == b.reward);
    }
  }
  SECTION("random rollouts end within the time limit and stay inside the bounds") {
    Rng actions(11);
    StepResult r;
    for (uint64_t episode = 0; episode < 5; ++episode) {
      env->reset(episode);
      int steps = 0;
      bool all_inside = true;
      do {
        env->step(actions.uniform_int(spec.num_actions), r);
        ++steps;
        all_inside = all_inside && inside(spec.observation_space, r.observation);
      } while (!r.terminated && !r.truncated && steps <= spec.max_episode_steps);
      CHECK(steps <= spec.max_episode_steps);
      CHECK(r.truncated == (steps == spec.max_episode_steps && !r.terminated));
      CHECK(all_inside);
      CHECK_THROWS_AS(env->step(0, r), std::logic_error);  // the episode is over
    }
  }
  SECTION("out-of-range actions are rejected") {
    env->reset(0);
    CHECK_THROWS(env->step(spec.num_actions));
    CHECK_THROWS(env->step(-1));
  }
}

TEST_CASE("the registry rejects unknown names and parameters, listing the valid ones",
          "[envs][registry]") {
  CHECK_THROWS_WITH(make_env("CartPole-v9"),
                    Catch::Contains("CartPole-v1") && Catch::Contains("Acrobot-v1"));
  CHECK_THROWS_WITH(make_env("Acrobot-v1", {{"torque_noise", "0.1"}}),
                    Catch::Contains("torque_noise_max") && Catch::Contains("unknown parameter"));
  CHECK_THROWS_WITH(make_env("Acrobot-v1", {{"dynamics", "fast"}}), Catch::Contains("book"));
  CHECK_THROWS_WITH(make_env("CartPole-v1", {{"max_episode_steps", "ten"}}),
                    Catch::Contains("integer"));
  CHECK(make_env("CartPole-v1", {{"max_episode_steps", "20"}})->spec().max_episode_steps == 20);
  CHECK(make_env("CartPole-v0")->spec().max_episode_steps == 200);
  CHECK(make_env("CartPole-v0")->spec().reward_threshold == Approx(195.0));
}

TEST_CASE("registered time limits and thresholds are Gymnasium's", "[envs][registry]") {
  CHECK(make_env("CartPole-v1")->spec().max_episode_steps == 500);
  CHECK(make_env("Acrobot-v1")->spec().max_episode_steps == 500);
  CHECK(make_env("MountainCar-v0")->spec().max_episode_steps == 200);
  CHECK(*make_env("Acrobot-v1")->spec().reward_threshold == -100.0);
  CHECK(*make_env("MountainCar-v0")->spec().reward_threshold == -110.0);
}

TEST_CASE("reset distributions are Gymnasium's", "[envs][reset]") {
  // CartPole: each state value uniform in [-0.05, 0.05]; MountainCar: position in [-0.6, -0.4],
  // velocity 0; Acrobot: uniform in [-0.1, 0.1], held as float32.
  auto cart = make_env("CartPole-v1");
  auto car = make_env("MountainCar-v0");
  auto acro = make_env("Acrobot-v1");
  double cart_min = 1, cart_max = -1, pos_min = 0, pos_max = -2;
  for (uint64_t seed = 0; seed < 2000; ++seed) {
    cart->reset(seed);
    for (double v : cart->state_vector())
      cart_min = std::min(cart_min, v), cart_max = std::max(cart_max, v);
    car->reset(seed);
    const auto s = car->state_vector();
    pos_min = std::min(pos_min, s[0]);
    pos_max = std::max(pos_max, s[0]);
    CHECK(s[1] == 0.0);
    acro->reset(seed);
    for (double v : acro->state_vector()) {
      CHECK(std::fabs(v) <= 0.1);
      CHECK(static_cast<double>(static_cast<float>(v)) == v);
    }
  }
  CHECK(cart_min >= -0.05);
  CHECK(cart_max <= 0.05);
  CHECK(cart_min < -0.049);
  CHECK(cart_max > 0.049);
  CHECK(pos_min >= -0.6);
  CHECK(pos_max <= -0.4);
  CHECK(pos_min < -0.599);
  CHECK(pos_max > -0.401);
}

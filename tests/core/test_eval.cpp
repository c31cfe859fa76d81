// Batched greedy evaluation: one VectorEnv copy per episode, each counted once.
#include <cmath>

#include <catch2/catch.hpp>

#include "base/input_error.h"
#include "envs/registry.h"
#include "ilpo/eval/greedy_eval.h"
#include "ilpo/methods/reference_methods.h"

using namespace ilpo;

namespace {

int controller(const float* v) {
  return 3.0f * v[2] + v[3] > 0.0f ? 1 : 0;
}

// A method that plays a fixed rule on every copy and counts its calls.
class RuleMethod : public methods::Method {
 public:
  explicit RuleMethod(bool good) : good_(good) {}
  std::string name() const override { return "rule"; }
  bool learns_online() const override { return false; }
  int act_online(const envs::Env&, const envs::Observation&) override { return 0; }
  void observe_online(const methods::OnlineTransition&) override {}
  void act_greedy(envs::VectorEnv& envs, std::vector<int>& actions) override {
    ++calls;
    actions.resize(static_cast<size_t>(envs.size()));
    const auto& obs = envs.observations().values;
    for (int i = 0; i < envs.size(); ++i)
      actions[static_cast<size_t>(i)] = good_ ? controller(obs.data() + 4 * i) : i % 2;
  }
  int calls = 0;

 private:
  bool good_;
};

double single_episode_return(uint64_t seed, bool good, int copy, int& length) {
  auto env = envs::make_env("CartPole-v1");
  envs::Observation obs = env->reset(seed);
  double total = 0.0;
  for (length = 1;; ++length) {
    const auto r = env->step(good ? controller(obs.values.data()) : copy % 2);
    total += r.reward;
    if (r.terminated || r.truncated) return total;
    obs = r.observation;
  }
}

}  // namespace

TEST_CASE("greedy evaluation runs each copy for exactly one seeded episode", "[eval]") {
  for (bool good : {false, true}) {
    RuleMethod method(good);
    eval::GreedyEvalOptions o;
    o.episodes = 6;
    o.seed = 100;
    const auto result = eval::evaluate_greedy(
        method, [] { return envs::make_env("CartPole-v1"); }, o);
    REQUIRE(result.episodes == 6);
    REQUIRE(result.returns.size() == 6);
    int longest = 0;
    double sum = 0.0;
    for (int i = 0; i < 6; ++i) {
      int length = 0;
      const double expected =
          single_episode_return(100 + static_cast<uint64_t>(i), good, i, length);
      INFO("copy " << i << (good ? " (controller)" : " (fixed action)"));
      CHECK(result.returns[static_cast<size_t>(i)] == expected);
      CHECK(result.lengths[static_cast<size_t>(i)] == length);
      longest = std::max(longest, length);
      sum += expected;
    }
    CHECK(method.calls == longest);  // one batched call per step until the last copy ends
    CHECK(result.mean == Approx(sum / 6));
    if (good) CHECK(result.mean > 200.0);
  }
}

TEST_CASE("evaluation statistics and argument checks", "[eval]") {
  const auto r = eval::summarize_returns({1.0, 3.0, 5.0, 7.0}, {1, 1, 1, 1});
  CHECK(r.mean == Approx(4.0));
  CHECK(r.std == Approx(std::sqrt(5.0)));  // population std
  CHECK(r.episodes == 4);
  RuleMethod method(true);
  eval::GreedyEvalOptions o;
  o.episodes = 0;
  CHECK_THROWS_AS(eval::evaluate_greedy(
                      method, [] { return envs::make_env("CartPole-v1"); }, o),
                  InputError);
}

TEST_CASE("eval epsilon: random actions at its rate, reproducible, and none at 0", "[eval]") {
  const auto make = [] { return envs::make_env("CartPole-v1"); };
  RuleMethod method(true);
  eval::GreedyEvalOptions o;
  o.episodes = 20;
  o.seed = 100;
  const auto greedy = eval::evaluate_greedy(method, make, o);
  CHECK(greedy.random_actions == 0);
  CHECK(greedy.decisions > 0);
  // ε = 0 draws nothing, whatever its seed: the greedy evaluation exactly.
  o.epsilon_seed = 12345;
  const auto zero = eval::evaluate_greedy(method, make, o);
  CHECK(zero.returns == greedy.returns);
  CHECK(zero.lengths == greedy.lengths);

  o.epsilon = 0.3;
  o.epsilon_seed = 7;
  const auto noisy = eval::evaluate_greedy(method, make, o);
  INFO("random actions " << noisy.random_actions << " of " << noisy.decisions);
  REQUIRE(noisy.decisions >= 1000);
  const double rate =
      static_cast<double>(noisy.random_actions) / static_cast<double>(noisy.decisions);
  CHECK(rate == Approx(0.3).margin(0.03));  // binomial std at 1,000 draws: 0.015
  CHECK(noisy.returns != greedy.returns);
  // The same seeds give the same episodes; another ε seed gives other ones.
  const auto again = eval::evaluate_greedy(method, make, o);
  CHECK(again.returns == noisy.returns);
  CHECK(again.random_actions == noisy.random_actions);
  o.epsilon_seed = 8;
  CHECK(eval::evaluate_greedy(method, make, o).returns != noisy.returns);
  // ε = 1: every action random, CartPole's random return (about 22), far from the controller's.
  o.epsilon = 1.0;
  const auto random = eval::evaluate_greedy(method, make, o);
  CHECK(random.random_actions == random.decisions);
  CHECK(random.mean < 60.0);
  CHECK(greedy.mean > 200.0);
  o.epsilon = 1.5;
  CHECK_THROWS_AS(eval::evaluate_greedy(method, make, o), InputError);
}

TEST_CASE("eval max_steps truncates evaluation episodes", "[eval]") {
  const auto make = [] { return envs::make_env("CartPole-v1"); };
  methods::ExpertMethod expert("scripted", make()->spec());
  eval::GreedyEvalOptions o;
  o.episodes = 4;
  o.seed = 3;
  const auto full = eval::evaluate_greedy(expert, make, o);
  for (int i = 0; i < 4; ++i) {
    CHECK(full.returns[static_cast<size_t>(i)] == 500.0);  // the expert lasts the time limit
    CHECK(full.lengths[static_cast<size_t>(i)] == 500);
  }
  o.max_steps = 37;
  const auto capped = eval::evaluate_greedy(expert, make, o);
  CHECK(capped.mean == 37.0);
  CHECK(capped.std == 0.0);
  for (int i = 0; i < 4; ++i) CHECK(capped.lengths[static_cast<size_t>(i)] == 37);
  CHECK(capped.decisions == 4 * 37);
  // A cap beyond the env's own limit changes nothing; one shorter than an episode that ends
  // earlier leaves that episode as it was.
  o.max_steps = 100000;
  CHECK(eval::evaluate_greedy(expert, make, o).returns == full.returns);
  RuleMethod fixed(false);  // alternating actions: episodes of a few dozen steps
  o.max_steps = 0;
  const auto short_full = eval::evaluate_greedy(fixed, make, o);
  o.max_steps = 1000;
  CHECK(eval::evaluate_greedy(fixed, make, o).returns == short_full.returns);
  o.max_steps = -1;
  CHECK_THROWS_AS(eval::evaluate_greedy(expert, make, o), InputError);
}

// The scripted experts must solve their tasks: mean return over 100 episodes (seeds 0..99, no
// noise) at or above the registered reward threshold.
#include <catch2/catch.hpp>

#include "envs/experts/expert.h"
#include "envs/registry.h"

using namespace ilpo::envs;

namespace {
double mean_return(const std::string& env_name, int episodes) {
  auto env = make_env(env_name);
  auto expert = make_expert("scripted", env->spec());
  double total = 0;
  StepResult r;
  for (int e = 0; e < episodes; ++e) {
    Observation obs = env->reset(static_cast<uint64_t>(e));
    expert->begin_episode();
    do {
      env->step(expert->act(*env, obs), r);
      total += r.reward;
      obs = r.observation;
    } while (!r.terminated && !r.truncated);
  }
  return total / episodes;
}
}  // namespace

TEST_CASE("scripted experts reach the solved threshold over 100 episodes", "[envs][experts]") {
  const std::string name =
      GENERATE(as<std::string>{}, "CartPole-v1", "Acrobot-v1", "MountainCar-v0");
  const double threshold = *make_env(name)->spec().reward_threshold;
  const double score = mean_return(name, 100);
  WARN(name << " scripted expert: mean return " << score << " over 100 episodes, threshold "
            << threshold);
  CHECK(score >= threshold);
}

TEST_CASE("unknown experts are rejected with the list of valid ones", "[envs][experts]") {
  auto env = make_env("CartPole-v1");
  CHECK_THROWS_WITH(make_expert("planner", env->spec()), Catch::Contains("scripted"));
}

TEST_CASE("an expert registered by the user is made by name, and a duplicate is refused",
          "[envs][experts]") {
  // A user's expert for a built-in environment: always push left.
  struct AlwaysLeft : Expert {
    std::string name() const override { return "always-left"; }
    int act(const Env&, const Observation&) override { return 0; }
  };
  ExpertRegistry registry;
  register_builtin_experts(registry);
  registry.add({"CartPole-v1", "always-left", "pushes left",
                [](const EnvSpec&) { return std::make_unique<AlwaysLeft>(); }});
  const auto env = make_env("CartPole-v1");
  CHECK(registry.names("CartPole-v1") == std::vector<std::string>{"scripted", "always-left"});
  CHECK(registry.make("always-left", env->spec())->name() == "always-left");
  CHECK(registry.make("scripted", env->spec())->name() ==
        make_expert("scripted", env->spec())->name());
  CHECK_THROWS_AS(registry.add({"CartPole-v1", "always-left", "again", nullptr}), std::logic_error);
  CHECK_THROWS_WITH(registry.make("always-right", env->spec()),
                    Catch::Contains("available: scripted, always-left"));
  // The process-wide registry holds only the built-in ones until a user adds more.
  CHECK(expert_names("CartPole-v1") == std::vector<std::string>{"scripted"});
}

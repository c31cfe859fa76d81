// ILPO end to end on CartPole-v1: step 1 on scripted demonstrations, step 2 online, evaluated
// greedily. A seeded behavioural test with a loose assertion (random play scores about 22).
#include <cstdio>

#include <torch/torch.h>
#include <catch2/catch.hpp>

#include "core_test_utils.h"
#include "envs/registry.h"
#include "ilpo/eval/greedy_eval.h"
#include "ilpo/methods/ilpo/ilpo_method.h"

using namespace ilpo;

namespace {

struct CurvePoint {
  int interactions;
  double mean_return;
};

std::vector<CurvePoint> run_ilpo(const data::TransitionSplit& demos, methods::IlpoOptions options,
                                 int interactions, int eval_every, int eval_episodes,
                                 std::vector<methods::Metric>* final_metrics = nullptr) {
  auto env = envs::make_env("CartPole-v1");
  methods::IlpoMethod method(options, env->spec(), demos);
  method.train_offline();
  std::vector<CurvePoint> curve;
  eval::GreedyEvalOptions eo;
  eo.episodes = eval_episodes;
  eo.seed = 10000;
  const auto factory = [] { return envs::make_env("CartPole-v1"); };
  envs::Observation obs = env->reset(options.seed + 500);
  envs::StepResult result;
  for (int t = 0; t <= interactions; ++t) {
    if (t % eval_every == 0) curve.push_back({t, eval::evaluate_greedy(method, factory, eo).mean});
    if (t == interactions) break;
    const int a = method.act_online(*env, obs);
    env->step(a, result);
    method.observe_online({obs, a, result});
    obs = (result.terminated || result.truncated) ? env->reset() : result.observation;
  }
  if (final_metrics) *final_metrics = method.metrics();
  return curve;
}

}  // namespace

TEST_CASE("ILPO on CartPole beats random play after a short step 1 and 100 interactions",
          "[ilpo][learning]") {
  const data::TransitionSplit demos{test::cartpole_demos(20000, 0.25, 0),
                                    test::cartpole_demos(2000, 0.25, 1)};
  methods::IlpoOptions o;
  o.step1_epochs = 3;
  o.seed = 0;
  std::vector<methods::Metric> metrics;
  const auto curve = run_ilpo(demos, o, 100, 50, 10, &metrics);
  for (const auto& p : curve)
    std::printf("ilpo cartpole: %d interactions -> mean return %.1f\n", p.interactions,
                p.mean_return);
  for (const auto& m : metrics) std::printf("  %s = %g\n", m.name.c_str(), m.value);
  CHECK(curve.back().mean_return > 150.0);
}

TEST_CASE("sweep: step-1 epochs CartPole needs for 500 by 100 interactions", "[.sweep]") {
  const data::TransitionSplit demos{test::cartpole_demos(50000, 0.25, 0),
                                    test::cartpole_demos(5000, 0.25, 1)};
  for (int epochs : {1, 2, 3, 5}) {
    for (uint64_t seed : {0, 1, 2}) {
      methods::IlpoOptions o;
      o.step1_epochs = epochs;
      o.seed = seed;
      std::vector<methods::Metric> metrics;
      const auto curve = run_ilpo(demos, o, 100, 50, 10, &metrics);
      std::printf("sweep epochs=%d seed=%llu:", epochs, static_cast<unsigned long long>(seed));
      for (const auto& p : curve) std::printf(" t%d=%.1f", p.interactions, p.mean_return);
      for (const auto& m : metrics)
        if (m.name == "step1_val_label_agreement" || m.name == "step1_val_l_min")
          std::printf(" %s=%.4f", m.name.c_str(), m.value);
      std::printf("\n");
      std::fflush(stdout);
    }
  }
}

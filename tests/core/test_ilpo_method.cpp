// IlpoMethod through the Method interface: options, exploration, checkpoints, metrics.
#include <cmath>
#include <filesystem>

#include <torch/torch.h>
#include <catch2/catch.hpp>

#include "core_test_utils.h"
#include "base/input_error.h"
#include "envs/random.h"
#include "envs/registry.h"
#include "ilpo/common/device.h"
#include "ilpo/methods/ilpo/ilpo_method.h"

using namespace ilpo;

namespace {

data::TransitionSplit ilpo_split() {
  static const data::TransitionSplit split{test::cartpole_demos(640, 0.25, 1),
                                           test::cartpole_demos(200, 0.25, 2)};
  return split;
}

methods::IlpoOptions quick_ilpo_options() {
  methods::IlpoOptions o;
  o.step1_epochs = 1;
  o.seed = 3;
  return o;
}

}  // namespace

TEST_CASE("IlpoMethod rejects bad options and unreadable observation spaces", "[ilpo][method]") {
  auto with = [](auto change) {
    methods::IlpoOptions o;
    change(o);
    return o;
  };
  const auto spec = test::cartpole_spec();
  CHECK_THROWS_AS(methods::IlpoMethod(with([](auto& o) { o.epsilon = 1.5; }), spec, {}),
                  InputError);
  CHECK_THROWS_AS(methods::IlpoMethod(with([](auto& o) { o.threads = 0; }), spec, {}), InputError);
  CHECK_THROWS_AS(methods::IlpoMethod(with([](auto& o) { o.step2_adam.lr = 0; }), spec, {}),
                  InputError);
  CHECK_THROWS_AS(methods::IlpoMethod(with([](auto& o) { o.device = "tpu"; }), spec, {}),
                  InputError);
  CHECK_THROWS_AS(methods::IlpoMethod(with([](auto& o) { o.latent_actions = -1; }), spec, {}),
                  InputError);
  CHECK_THROWS_AS(methods::IlpoMethod(with([](auto& o) { o.remap_fitting_rows = true; }), spec, {}),
                  InputError);
  CHECK_THROWS_AS(methods::IlpoMethod(with([](auto& o) { o.reset_on_misfit = true; }), spec, {}),
                  InputError);
  CHECK_THROWS_AS(methods::IlpoMethod(with([](auto& o) { o.step1_restarts = 0; }), spec, {}),
                  InputError);
  auto image = spec;
  image.observation_space.dtype = envs::ObsDtype::UInt8;
  image.observation_space.shape = {64, 64, 3};
  CHECK_THROWS_AS(methods::IlpoMethod(methods::IlpoOptions{}, image, {}), InputError);
  CHECK(methods::parse_label_distance("embedding") == methods::LabelDistance::Embedding);
  CHECK(common::parse_device("cpu").is_cpu());
  CHECK_THROWS_AS(common::parse_device("cuda:x"), InputError);
  if (!torch::cuda::is_available()) {
    CHECK(common::resolve_device("auto").is_cpu());
    CHECK_THROWS_AS(common::parse_device("cuda"), InputError);
  } else {
    CHECK(common::resolve_device("auto").is_cuda());
  }
  CHECK_THROWS_AS(methods::parse_label_distance("cosine"), InputError);
}

TEST_CASE("IlpoMethod acts only after train_offline, and explores with probability epsilon",
          "[ilpo][method]") {
  auto env = envs::make_env("CartPole-v1");
  const envs::Observation obs = env->reset(0);
  methods::IlpoOptions o = quick_ilpo_options();
  o.latent_actions = 3;  // |Z| need not equal |A|
  o.epsilon = 0.0;
  methods::IlpoMethod greedy(o, env->spec(), ilpo_split());
  CHECK(greedy.num_latents() == 3);
  CHECK_THROWS_AS(greedy.act_online(*env, obs), std::logic_error);
  greedy.train_offline();
  CHECK(greedy.step1_history().size() == 1);

  // epsilon 0: act_online is the greedy policy act_greedy computes for a batch.
  envs::VectorEnv vec([] { return envs::make_env("CartPole-v1"); }, envs::VectorEnvOptions{8, 1});
  vec.reset(50);
  std::vector<int> batch;
  greedy.act_greedy(vec, batch);
  REQUIRE(batch.size() == 8);
  for (int i = 0; i < 8; ++i) {
    envs::Observation one;
    one.values.assign(vec.observations().values.begin() + 4 * i,
                      vec.observations().values.begin() + 4 * (i + 1));
    CHECK(greedy.act_online(*env, one) == batch[static_cast<size_t>(i)]);
  }

  o.epsilon = 1.0;
  methods::IlpoMethod random(o, env->spec(), ilpo_split());
  random.train_offline();
  int ones = 0;
  for (int t = 0; t < 400; ++t) ones += random.act_online(*env, obs);
  CHECK(ones > 150);
  CHECK(ones < 250);
  CHECK(test::metric(random.metrics(), "step2_explore_fraction") == 1.0);
}

TEST_CASE("IlpoMethod labels, stores and learns from online transitions", "[ilpo][method]") {
  auto env = envs::make_env("CartPole-v1");
  methods::IlpoMethod m(quick_ilpo_options(), env->spec(), ilpo_split());
  m.train_offline();
  const auto before = m.metrics();
  CHECK(test::metric(before, "step1_epochs") == 1);
  CHECK(test::metric(before, "step1_l_min") > 0.0);
  CHECK(test::metric(before, "step2_buffer") == 0);
  const double agreement = test::metric(before, "step1_val_label_agreement");
  CHECK(agreement >= 0.5);  // best map of 2 latents to 2 actions is never below half
  CHECK(agreement <= 1.0);
  // Sending every latent to the most common action is one of the maps agreement maximises over.
  CHECK(agreement >= test::metric(before, "step1_val_label_chance"));

  envs::Observation obs = env->reset(7);
  envs::StepResult result;
  for (int t = 0; t < 40; ++t) {
    const int a = m.act_online(*env, obs);
    env->step(a, result);
    m.observe_online({obs, a, result});
    obs = (result.terminated || result.truncated) ? env->reset() : result.observation;
  }
  const auto after = m.metrics();
  CHECK(test::metric(after, "step2_buffer") == 40);
  CHECK(test::metric(after, "step2_updates") == 40 - 32 + 1);
  CHECK(std::isfinite(test::metric(after, "step2_loss")));
  CHECK(test::metric(after, "step2_remap_accuracy") >= 0.0);
}

TEST_CASE("with remap_fitting_rows the remap learns only from the transitions that fitted",
          "[ilpo][method]") {
  auto env = envs::make_env("CartPole-v1");
  methods::IlpoOptions o = quick_ilpo_options();
  o.outcome_memory = true;
  methods::IlpoMethod every_row(o, env->spec(), ilpo_split());
  o.remap_fitting_rows = true;
  methods::IlpoMethod fitting(o, env->spec(), ilpo_split());
  every_row.train_offline();
  fitting.train_offline();
  // The same transitions to both: a uniformly random policy's.
  envs::Observation obs = env->reset(11);
  envs::StepResult result;
  envs::Rng rng(5);
  for (int t = 0; t < 60; ++t) {
    const int a = rng.uniform_int(2);
    env->step(a, result);
    every_row.observe_online({obs, a, result});
    fitting.observe_online({obs, a, result});
    obs = (result.terminated || result.truncated) ? env->reset() : result.observation;
  }
  const auto all = every_row.metrics(), fit = fitting.metrics();
  CHECK(test::metric(all, "step2_buffer") == 60);
  // Step 1 and the costs are the same in both, so the same rows fitted.
  const double fitted = test::metric(all, "step2_fitting_transitions");
  CHECK(test::metric(fit, "step2_fitting_transitions") == fitted);
  CHECK(test::metric(fit, "step2_buffer") == fitted);
  CHECK(fitted > 0);
  CHECK(fitted < 60);
}

TEST_CASE("reset_on_misfit ends the episode after a misfit while an action is untried",
          "[ilpo][method]") {
  auto env = envs::make_env("CartPole-v1");
  methods::IlpoOptions o = quick_ilpo_options();
  o.outcome_memory = true;
  methods::IlpoMethod plain(o, env->spec(), ilpo_split());
  o.reset_on_misfit = true;
  methods::IlpoMethod resetting(o, env->spec(), ilpo_split());
  plain.train_offline();
  resetting.train_offline();
  // The same transitions to both; one action at one state, then the other action there.
  envs::Observation obs = env->reset(11);
  envs::StepResult result;
  envs::Rng rng(5);
  int requests = 0, misfits = 0;
  for (int t = 0; t < 60; ++t) {
    const int a = rng.uniform_int(2);
    env->step(a, result);
    const double fitted_before = test::metric(resetting.metrics(), "step2_fitting_transitions");
    plain.observe_online({obs, a, result});
    resetting.observe_online({obs, a, result});
    const bool misfit =
        test::metric(resetting.metrics(), "step2_fitting_transitions") == fitted_before;
    misfits += misfit;
    CHECK_FALSE(plain.ends_training_episode());
    if (resetting.ends_training_episode()) {
      ++requests;
      CHECK(misfit);  // a transition that fitted never ends the episode
      // Once the other action has been tried at the same state, a misfit there no longer does.
      resetting.observe_online({obs, 1 - a, result});
      resetting.observe_online({obs, a, result});
      CHECK_FALSE(resetting.ends_training_episode());
    }
    obs = (result.terminated || result.truncated) ? env->reset() : result.observation;
  }
  CHECK(requests > 0);
  CHECK(requests <= misfits);
  CHECK(test::metric(resetting.metrics(), "step2_misfit_resets") == requests);
  CHECK(std::isnan(test::metric(plain.metrics(), "step2_misfit_resets")));
}

TEST_CASE("a saved step 1 is reused by another run and must fit its options",
          "[ilpo][method][checkpoint]") {
  const auto spec = test::cartpole_spec();
  const auto dir =
      std::filesystem::temp_directory_path() / ("ilpo_method_test_" + std::to_string(::getpid()));
  const std::string path = (dir / "step1.pt").string();
  methods::IlpoOptions o = quick_ilpo_options();
  o.normalize = true;
  methods::IlpoMethod first(o, spec, ilpo_split());
  first.train_offline();
  first.save_step1(path);

  o.step1_checkpoint = path;
  o.seed = 99;  // a different step-2 seed reuses the same step 1
  methods::IlpoMethod second(o, spec, ilpo_split());
  second.train_offline();
  CHECK(second.step1_history().empty());  // loaded, not trained
  CHECK(second.step1_summary().epochs == 1);
  CHECK(second.step1_summary().l_min == first.step1_summary().l_min);
  {
    torch::NoGradGuard no_grad;
    const torch::Tensor s = torch::randn({5, 4});
    CHECK(torch::equal(first.latent_model()->policy_logits(s),
                       second.latent_model()->policy_logits(s)));
  }
  const std::string step2 = (dir / "step2.pt").string();
  second.save_step2(step2);
  CHECK(std::filesystem::is_regular_file(step2));

  methods::IlpoOptions wrong_z = o;
  wrong_z.latent_actions = 3;
  methods::IlpoMethod bad_z(wrong_z, spec, ilpo_split());
  CHECK_THROWS_AS(bad_z.train_offline(), InputError);
  methods::IlpoOptions wrong_norm = o;
  wrong_norm.normalize = false;
  methods::IlpoMethod bad_norm(wrong_norm, spec, ilpo_split());
  CHECK_THROWS_AS(bad_norm.train_offline(), InputError);
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
}

TEST_CASE("step-1 restarts keep the model with the lowest held-out L_min + L_exp",
          "[ilpo][method]") {
  const auto spec = test::cartpole_spec();
  methods::IlpoOptions o = quick_ilpo_options();
  methods::IlpoMethod single(o, spec, ilpo_split());
  single.train_offline();
  o.step1_restarts = 4;
  methods::IlpoMethod restarted(o, spec, ilpo_split());
  std::vector<methods::Step1EpochStats> epochs;
  restarted.set_epoch_callback([&](const auto& s) { epochs.push_back(s); });
  restarted.train_offline();
  const methods::Step1Summary& kept = restarted.step1_summary();
  CHECK(epochs.size() == 4);  // one epoch per restart
  CHECK(kept.restarts == 4);
  REQUIRE(kept.restart >= 0);
  REQUIRE(kept.restart < 4);
  // The kept model is the restart whose last epoch scored lowest, and its numbers are its own.
  const auto score = [](const auto& s) { return s.val_l_min + s.val_l_exp; };
  for (const auto& e : epochs) CHECK(score(kept) <= score(e));
  CHECK(score(kept) == score(epochs[static_cast<size_t>(kept.restart)]));
  CHECK(test::metric(restarted.metrics(), "step1_restart") == kept.restart);
  // Restart 0 is the single run's model.
  CHECK(epochs[0].val_l_min == single.step1_summary().val_l_min);
  CHECK(epochs[0].val_l_exp == single.step1_summary().val_l_exp);
  if (kept.restart == 0) {
    WARN("restart 0 won: the kept model is the single run's");
  } else {
    torch::NoGradGuard no_grad;
    const torch::Tensor s = torch::randn({5, 4});
    CHECK_FALSE(torch::equal(single.latent_model()->policy_logits(s),
                             restarted.latent_model()->policy_logits(s)));
  }
  // Choosing needs held-out demonstrations.
  methods::IlpoMethod blind(o, spec, {ilpo_split().train, {}});
  CHECK_THROWS_AS(blind.train_offline(), InputError);
}

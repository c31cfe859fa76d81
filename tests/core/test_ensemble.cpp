// The step-1 ensemble: K seeds trained as one stacked network must end where K separate
// IlpoMethod runs with those seeds end, and seeds must not leak into each other.
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>

#include <torch/torch.h>
#include <catch2/catch.hpp>

#include "core_test_utils.h"
#include "base/input_error.h"
#include "envs/registry.h"
#include "ilpo/ensemble/step1_ensemble_trainer.h"
#include "ilpo/ensemble/train_step1_ensemble.h"
#include "ilpo/methods/divergence.h"
#include "ilpo/methods/ilpo/ilpo_method.h"

using namespace ilpo;

namespace {

data::TransitionSplit cartpole_split(int64_t train_rows, int64_t validation_rows) {
  const data::Transitions all = test::cartpole_demos(train_rows + validation_rows, 0.25, 3);
  const auto rows = [&](int64_t begin, int64_t len) {
    data::Transitions t;
    t.states = all.states.narrow(0, begin, len);
    t.next_states = all.next_states.narrow(0, begin, len);
    t.actions = all.actions.narrow(0, begin, len);
    t.rewards = all.rewards.narrow(0, begin, len);
    return t;
  };
  return {rows(0, train_rows), rows(train_rows, validation_rows)};
}

double max_difference(const torch::OrderedDict<std::string, torch::Tensor>& a,
                      const torch::OrderedDict<std::string, torch::Tensor>& b) {
  torch::NoGradGuard no_grad;
  REQUIRE(a.size() == b.size());
  double worst = 0.0;
  for (const auto& p : a)
    worst = std::max(worst, (p.value() - b[p.key()]).abs().max().item<double>());
  return worst;
}

double max_parameter_difference(const nets::LatentModel& a, const nets::LatentModel& b) {
  return max_difference(a->named_parameters(), b->named_parameters());
}

/// The standardisers' statistics.
double max_buffer_difference(const nets::LatentModel& a, const nets::LatentModel& b) {
  return max_difference(a->named_buffers(), b->named_buffers());
}

methods::IlpoOptions small_options() {
  methods::IlpoOptions o;
  o.step1_epochs = 3;  // 3 epochs of 100 batches: 300 gradient steps
  o.normalize = true;
  return o;
}

}  // namespace

TEST_CASE("step-1 ensemble of 3 seeds matches 3 separate IlpoMethod runs", "[ensemble]") {
  const envs::EnvSpec spec = envs::make_env("CartPole-v1")->spec();
  const data::TransitionSplit demos = cartpole_split(3200, 400);
  const methods::IlpoOptions base = small_options();
  const std::vector<uint64_t> seeds{0, 7, 42};

  const auto trained = ensemble::train_step1_ensemble(base, seeds, spec, demos);
  REQUIRE(trained.size() == seeds.size());
  for (size_t i = 0; i < seeds.size(); ++i) {
    methods::IlpoOptions o = base;
    o.seed = seeds[i];
    methods::IlpoMethod single(o, spec, demos);
    single.train_offline();
    const methods::Step1Summary& want = single.step1_summary();
    const methods::Step1Summary& got = trained[i].summary;
    INFO("seed " << seeds[i]);
    CHECK(trained[i].seed == seeds[i]);
    CHECK(trained[i].divergence.empty());
    CHECK(got.seed == want.seed);
    CHECK(got.steps == want.steps);
    CHECK(got.steps == 300);
    CHECK(got.normalize == want.normalize);
    CHECK(got.l_min == Approx(want.l_min).epsilon(1e-4));
    CHECK(got.l_exp == Approx(want.l_exp).epsilon(1e-4));
    CHECK(got.val_l_min == Approx(want.val_l_min).epsilon(1e-3));
    REQUIRE(trained[i].history.size() == single.step1_history().size());
    for (size_t e = 0; e < trained[i].history.size(); ++e)
      CHECK(trained[i].history[e].l_min == Approx(single.step1_history()[e].l_min).epsilon(1e-4));
    // Float rounding differs (batched products), and Adam's normalised update turns a
    // rounding-level difference in a near-zero gradient into a step of up to lr = 2e-4: after
    // 300 steps differences of a few 1e-4 are rounding (the exactness of one step is tested
    // below); another seed's weights differ by more than 1e-2.
    CHECK(max_parameter_difference(trained[i].model, single.latent_model()) < 2e-3);
    CHECK(trained[i].model->normalizes());
    CHECK(max_buffer_difference(trained[i].model, single.latent_model()) == 0.0);
  }
  // The seeds really are different runs (a shared seed or data order would make them equal).
  CHECK(max_parameter_difference(trained[0].model, trained[1].model) > 1e-2);
  CHECK(max_parameter_difference(trained[1].model, trained[2].model) > 1e-2);
}

TEST_CASE("one ensemble step is every seed's own Step1Trainer step", "[ensemble]") {
  const auto make = [](uint64_t seed) {
    torch::manual_seed(seed);
    nets::LatentModelOptions o;
    o.observation_shape = {6};  // Acrobot-v1 sizes
    o.latents = 3;
    return nets::LatentModel(o);
  };
  // On the CPU the ensemble runs the hand-written pass per copy; the batched autograd pass is
  // what other devices use. Both must be each seed's own step.
  for (const bool fused : {true, false}) {
    CAPTURE(fused);
    methods::Step1Options options;
    options.fused_mlp_kernel = fused;
    const std::vector<uint64_t> seeds{3, 4, 5};
    std::vector<nets::LatentModel> stacked_models, single_models;
    for (uint64_t s : seeds) {
      stacked_models.push_back(make(s));
      single_models.push_back(make(s));
    }
    ensemble::Step1EnsembleTrainer ensemble(stacked_models, options, {0, 0, 0});
    std::vector<std::unique_ptr<methods::Step1Trainer>> singles;
    for (auto& m : single_models)
      singles.push_back(std::make_unique<methods::Step1Trainer>(m, options));
    torch::manual_seed(99);
    for (int step = 0; step < 5; ++step) {
      const torch::Tensor states = torch::randn({3, 32, 6}),
                          deltas = 0.3 * torch::randn({3, 32, 6});
      const ensemble::StackedStep1Losses got = ensemble.step(states, deltas);
      for (size_t k = 0; k < 3; ++k) {
        const methods::Step1Losses want = singles[k]->step(states[k], deltas[k]);
        INFO("step " << step << " seed " << seeds[k]);
        CHECK(got.l_min[k].item<double>() == Approx(want.l_min.item<double>()).epsilon(1e-5));
        CHECK(got.l_exp[k].item<double>() == Approx(want.l_exp.item<double>()).epsilon(1e-5));
      }
    }
    ensemble.write_back();
    for (size_t k = 0; k < 3; ++k)
      CHECK(max_parameter_difference(stacked_models[k], single_models[k]) < 1e-5);
    // The steps moved the weights (by about lr = 2e-4 each, 1e-3 in all), so the comparison above
    // has teeth.
    CHECK(max_parameter_difference(stacked_models[0], make(3)) > 5e-4);
  }
}

TEST_CASE("an ensemble seed's checkpoint is what IlpoMethod loads as its step 1", "[ensemble]") {
  const envs::EnvSpec spec = envs::make_env("CartPole-v1")->spec();
  const data::TransitionSplit demos = cartpole_split(640, 160);
  methods::IlpoOptions base = small_options();
  base.step1_epochs = 1;
  const auto trained = ensemble::train_step1_ensemble(base, {5, 6}, spec, demos);
  const auto dir =
      std::filesystem::temp_directory_path() / ("ilpo_ensemble_ckpt_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  base.seed = 6;
  base.step1_checkpoint = ensemble::write_step1_checkpoint(trained[1], dir.string());
  methods::IlpoMethod loaded(base, spec, demos);
  loaded.train_offline();
  CHECK(max_parameter_difference(loaded.latent_model(), trained[1].model) == 0.0);
  CHECK(loaded.step1_summary().seed == 6);
  CHECK(loaded.step1_summary().l_min == trained[1].summary.l_min);
  std::filesystem::remove_all(dir);
}

TEST_CASE("a diverged ensemble seed is reported and leaves the other seeds alone", "[ensemble]") {
  const data::TransitionSplit demos = cartpole_split(640, 0);
  const auto make = [](uint64_t seed) {
    torch::manual_seed(seed);
    nets::LatentModelOptions o;
    o.observation_shape = {4};
    o.latents = 2;
    return nets::LatentModel(o);
  };
  methods::Step1Options options;
  options.epochs = 2;
  // Copies 0 and 2 next to a copy whose weights are NaN, against the same two copies alone.
  std::vector<nets::LatentModel> three{make(1), make(2), make(3)};
  {
    torch::NoGradGuard no_grad;
    three[1]->encoder->parameters()[0].fill_(std::numeric_limits<float>::quiet_NaN());
  }
  ensemble::Step1EnsembleTrainer with_nan(three, options, {11, 12, 13});
  with_nan.fit(demos.train, demos.validation);
  std::vector<nets::LatentModel> two{make(1), make(3)};
  ensemble::Step1EnsembleTrainer clean(two, options, {11, 13});
  clean.fit(demos.train, demos.validation);

  CHECK(with_nan.divergence(0).empty());
  CHECK_FALSE(with_nan.divergence(1).empty());
  CHECK(with_nan.divergence(2).empty());
  CHECK(max_parameter_difference(with_nan.models()[0], clean.models()[0]) < 1e-5);
  CHECK(max_parameter_difference(with_nan.models()[2], clean.models()[1]) < 1e-5);
  ensemble::TrainedStep1 diverged;
  diverged.model = with_nan.models()[1];
  diverged.divergence = with_nan.divergence(1);
  CHECK_THROWS_AS(ensemble::write_step1_checkpoint(diverged, "."), methods::DivergenceError);
}

TEST_CASE("the step-1 ensemble rejects what it cannot train", "[ensemble]") {
  const envs::EnvSpec spec = envs::make_env("CartPole-v1")->spec();
  const data::TransitionSplit demos = cartpole_split(64, 0);
  methods::IlpoOptions base = small_options();
  CHECK_THROWS_AS(ensemble::train_step1_ensemble(base, {}, spec, demos), InputError);
  CHECK_THROWS_AS(ensemble::train_step1_ensemble(base, {1, 1}, spec, demos), InputError);
  methods::IlpoOptions conv = base;
  conv.net_kind = nets::NetKind::Conv;
  CHECK_THROWS_AS(ensemble::train_step1_ensemble(conv, {1}, spec, demos), InputError);
  methods::IlpoOptions loaded = base;
  loaded.step1_checkpoint = "somewhere/ilpo_step1.pt";
  CHECK_THROWS_AS(ensemble::train_step1_ensemble(loaded, {1}, spec, demos), InputError);
  methods::IlpoOptions big_batch = base;
  big_batch.step1_batch_size = 65;
  CHECK_THROWS_AS(ensemble::train_step1_ensemble(big_batch, {1}, spec, demos), InputError);
}

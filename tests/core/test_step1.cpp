// ILPO step 1: the losses, their gradients, the optimiser and learning on a world with known modes.
#include <cmath>

#include <torch/torch.h>
#include <catch2/catch.hpp>

#include "base/input_error.h"
#include "ilpo/common/flat_adam.h"
#include "ilpo/common/seeding.h"
#include "ilpo/methods/ilpo/step1_trainer.h"

#include "core_test_utils.h"

using namespace ilpo;

namespace {

nets::LatentModel make_model(int64_t dims, int64_t latents, uint64_t seed) {
  torch::manual_seed(seed);
  nets::LatentModelOptions o;
  o.observation_shape = {dims};
  o.latents = latents;
  return nets::LatentModel(o);
}

// The losses written the plain way, as the paper states them (autograd does the gradients).
methods::Step1Losses reference_losses(const nets::LatentModelOutput& out,
                                      const torch::Tensor& target) {
  const torch::Tensor err = (out.deltas - target.unsqueeze(1)).pow(2).sum(-1);
  const torch::Tensor p = torch::softmax(out.logits, -1);
  const torch::Tensor expectation = (p.unsqueeze(-1) * out.deltas.detach()).sum(1);
  return {std::get<0>(err.min(1)).mean(), (target - expectation).pow(2).sum(-1).mean()};
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

data::Transitions bimodal_world(int64_t n, double p_up, uint64_t seed) {
  torch::manual_seed(seed);
  data::Transitions t;
  t.states = torch::rand({n, 1}) * 10.0 - 5.0;
  const torch::Tensor up = torch::rand({n, 1}) < p_up;
  t.next_states = t.states + torch::where(up, torch::ones({n, 1}), -torch::ones({n, 1}));
  t.actions = up.view({n}).to(torch::kInt64);
  t.rewards = torch::zeros({n});
  return t;
}

}  // namespace

TEST_CASE("L_min and L_exp match hand-computed values", "[ilpo][step1]") {
  nets::LatentModelOutput out;
  out.deltas = torch::tensor({1.0f, 0.0f, 0.0f, 2.0f, 2.0f, 2.0f, 0.5f, 0.0f}).view({2, 2, 2});
  out.logits = torch::tensor({0.0f, static_cast<float>(std::log(3.0)), 0.0f, 0.0f}).view({2, 2});
  const torch::Tensor target = torch::tensor({1.0f, 1.0f, 1.0f, 0.0f}).view({2, 2});
  // Row 0: errors 1 (z0) and 2 (z1); row 1: 5 and 0.25. L_min = (1 + 0.25) / 2.
  // Row 0: p = (1/4, 3/4), E[G] = (0.25, 1.5), residual² = 0.5625 + 0.25;
  // row 1: p = (1/2, 1/2), E[G] = (1.25, 1), residual² = 0.0625 + 1. L_exp = (0.8125 + 1.0625) / 2.
  const methods::Step1Losses l = methods::step1_losses(out, target);
  CHECK(l.l_min.item<double>() == Approx(0.625).epsilon(1e-6));
  CHECK(l.l_exp.item<double>() == Approx(0.9375).epsilon(1e-6));
}

TEST_CASE("held-out L_min and L_exp are the training losses' values, in any chunk size",
          "[ilpo][step1]") {
  const data::Transitions t = bimodal_world(300, 0.6, 5);
  nets::LatentModel model = make_model(1, 2, 6);
  torch::NoGradGuard no_grad;
  const methods::Step1Losses want =
      reference_losses(model->forward(t.states), t.next_states - t.states);
  for (int64_t chunk : {7, 4096}) {
    const methods::Step1LossValues got =
        methods::evaluate_step1_losses(*model, t.states, t.next_states - t.states, chunk);
    CHECK(got.l_min == Approx(want.l_min.item<double>()).epsilon(1e-5));
    CHECK(got.l_exp == Approx(want.l_exp.item<double>()).epsilon(1e-5));
  }
  const methods::Step1LossValues none =
      methods::evaluate_step1_losses(*model, t.states.narrow(0, 0, 0), t.states.narrow(0, 0, 0));
  CHECK(std::isnan(none.l_min));
  CHECK(std::isnan(none.l_exp));
}

TEST_CASE("the fused losses agree with the plain formulation, values and gradients",
          "[ilpo][step1]") {
  nets::LatentModel model = make_model(3, 3, 4);
  const torch::Tensor s = torch::randn({16, 3});
  const torch::Tensor d = torch::randn({16, 3});
  const auto fused = methods::step1_losses(*model, s, d);
  const auto plain = reference_losses(model->forward(s), d);
  CHECK(fused.l_min.item<double>() == Approx(plain.l_min.item<double>()).epsilon(1e-5));
  CHECK(fused.l_exp.item<double>() == Approx(plain.l_exp.item<double>()).epsilon(1e-5));
  for (int which = 0; which < 2; ++which) {
    const auto gf =
        test::gradients_by_name(model, which == 0 ? methods::step1_losses(*model, s, d).l_min
                                                  : methods::step1_losses(*model, s, d).l_exp);
    const auto out = model->forward(s);
    const auto ref = reference_losses(out, d);
    const auto gr = test::gradients_by_name(model, which == 0 ? ref.l_min : ref.l_exp);
    for (const auto& [name, g] : gr) {
      INFO((which == 0 ? "L_min " : "L_exp ") << name);
      CHECK((gf.at(name) - g).abs().max().item<double>() <=
            1e-5 + 1e-4 * g.abs().max().item<double>());
    }
  }
}

TEST_CASE("L_exp leaves G untouched and L_min leaves pi untouched", "[ilpo][step1]") {
  nets::LatentModel model = make_model(4, 2, 5);
  const torch::Tensor s = torch::randn({32, 4});
  const torch::Tensor d = torch::randn({32, 4});
  const auto g_exp = test::gradients_by_name(model, methods::step1_losses(*model, s, d).l_exp);
  const auto g_min = test::gradients_by_name(model, methods::step1_losses(*model, s, d).l_min);
  int generator_params = 0, policy_params = 0;
  for (const auto& [name, g] : g_exp) {
    INFO(name);
    const double exp_norm = g.abs().sum().item<double>();
    const double min_norm = g_min.at(name).abs().sum().item<double>();
    if (starts_with(name, "generator.")) {
      ++generator_params;
      CHECK(exp_norm == 0.0);
      CHECK(min_norm > 0.0);
    } else if (starts_with(name, "policy.")) {
      ++policy_params;
      CHECK(min_norm == 0.0);
      CHECK(exp_norm > 0.0);
    } else {  // the embedding E_p learns from both
      CHECK(exp_norm > 0.0);
      CHECK(min_norm > 0.0);
    }
  }
  CHECK(generator_params == 7);
  CHECK(policy_params == 2);
}

TEST_CASE("FlatAdam follows torch::optim::Adam", "[ilpo][step1]") {
  nets::LatentModel a = make_model(4, 2, 6);
  nets::LatentModel b = make_model(4, 2, 6);
  const common::AdamConfig config{2e-3, 0.5, 0.999, 1e-8};
  common::FlatAdam flat(a->parameters(), config);
  torch::optim::Adam reference(
      b->parameters(),
      torch::optim::AdamOptions(config.lr).betas({config.beta1, config.beta2}).eps(config.eps));
  torch::manual_seed(7);
  for (int step = 0; step < 50; ++step) {
    const torch::Tensor s = torch::randn({32, 4}), d = torch::randn({32, 4});
    flat.zero_grad();
    auto la = methods::step1_losses(*a, s, d);
    (la.l_min + la.l_exp).backward();
    flat.step();
    reference.zero_grad();
    auto lb = methods::step1_losses(*b, s, d);
    (lb.l_min + lb.l_exp).backward();
    reference.step();
  }
  CHECK(flat.steps() == 50);
  const auto pb = b->named_parameters();
  for (const auto& p : a->named_parameters()) {
    INFO(p.key());
    CHECK((p.value() - pb[p.key()]).abs().max().item<double>() < 1e-5);
  }
  // The parameters really live in the flat buffer: a step moves the module's own tensors.
  const torch::Tensor before = a->named_parameters()["policy.fc.weight"].clone();
  flat.zero_grad();
  auto la = methods::step1_losses(*a, torch::randn({32, 4}), torch::randn({32, 4}));
  (la.l_min + la.l_exp).backward();
  flat.step();
  CHECK((a->named_parameters()["policy.fc.weight"] - before).abs().sum().item<double>() > 0.0);
}

TEST_CASE("step 1 finds both modes of a +1/-1 world and their probabilities",
          "[ilpo][step1][learning]") {
  common::set_torch_threads(1);
  const data::Transitions train = bimodal_world(4000, 0.7, 11);
  const data::Transitions val = bimodal_world(1000, 0.7, 12);
  nets::LatentModel model = make_model(1, 2, 13);
  methods::Step1Options o;
  o.epochs = 12;
  o.adam.lr = 1e-3;
  o.seed = 14;
  methods::Step1Trainer trainer(model, o);
  std::vector<methods::Step1EpochStats> seen;
  const methods::Step1Summary summary =
      trainer.fit(train, val, [&](const auto& s) { seen.push_back(s); });
  REQUIRE(seen.size() == 12);
  CHECK(seen.back().steps == 12 * (4000 / 32));
  CHECK(summary.val_l_min < 0.02);  // both modes predicted: min over z of the error is ~0
  // A mixed policy cannot predict a ±1 step better than its variance 4 p (1 - p) = 0.84.
  CHECK(summary.val_l_exp == Approx(0.84).margin(0.1));
  CHECK(summary.val_l_exp == seen.back().val_l_exp);

  torch::NoGradGuard no_grad;
  const torch::Tensor s = torch::linspace(-4.5, 4.5, 50).view({50, 1});
  const auto out = model->forward(s);
  const torch::Tensor g = out.deltas.squeeze(-1);  // 50 x 2
  const torch::Tensor up = g.argmax(1);            // which latent moves up, per state
  const torch::Tensor upper = std::get<0>(g.max(1)), lower = std::get<0>(g.min(1));
  INFO("G upper mean " << upper.mean().item<double>() << ", lower mean "
                       << lower.mean().item<double>());
  CHECK((upper - 1.0).abs().max().item<double>() < 0.15);
  CHECK((lower + 1.0).abs().max().item<double>() < 0.15);
  // The same latent means "up" everywhere, and π gives it about 0.7.
  CHECK(up.eq(up[0]).all().item<bool>());
  const torch::Tensor p_up = torch::softmax(out.logits, 1).gather(1, up.view({50, 1}));
  INFO("pi(up) mean " << p_up.mean().item<double>());
  CHECK(std::abs(p_up.mean().item<double>() - 0.7) < 0.06);
  CHECK((p_up - 0.7).abs().max().item<double>() < 0.12);
}

TEST_CASE("step 1 is deterministic given its seeds", "[ilpo][step1]") {
  common::set_torch_threads(1);
  const data::Transitions train = bimodal_world(640, 0.5, 21);
  auto run = [&](uint64_t shuffle_seed) {
    nets::LatentModel model = make_model(1, 2, 22);
    methods::Step1Options o;
    o.epochs = 2;
    o.seed = shuffle_seed;
    methods::Step1Trainer(model, o).fit(train, {});
    return model->named_parameters()["policy.fc.weight"].clone();
  };
  const torch::Tensor a = run(1), b = run(1), c = run(2);
  CHECK(torch::equal(a, b));
  CHECK_FALSE(torch::equal(a, c));
}

TEST_CASE("normalisation fits and stores the training statistics", "[ilpo][step1]") {
  torch::manual_seed(31);
  data::Transitions train;
  train.states =
      torch::randn({320, 2}) * torch::tensor({3.0f, 0.5f}) + torch::tensor({1.0f, -4.0f});
  train.next_states = train.states + torch::randn({320, 2}) * torch::tensor({0.1f, 2.0f});
  nets::LatentModel model = make_model(2, 2, 32);
  CHECK_FALSE(model->normalizes());
  methods::Step1Options o;
  o.epochs = 1;
  o.normalize = true;
  methods::Step1Trainer(model, o).fit(train, {});
  CHECK(model->normalizes());
  const torch::Tensor deltas = train.next_states - train.states;
  CHECK((model->state_norm->mean() - train.states.mean(0)).abs().max().item<double>() < 1e-4);
  CHECK((model->delta_norm->std() - deltas.std(0, false)).abs().max().item<double>() < 1e-4);
  // Model coordinates of the training data are standardised.
  const auto batch = methods::to_model_coordinates(*model, train);
  CHECK(batch.deltas.std(0, false).sub(1).abs().max().item<double>() < 1e-4);

  nets::LatentModel plain = make_model(2, 2, 32);
  o.normalize = false;
  methods::Step1Trainer(plain, o).fit(train, {});
  CHECK_FALSE(plain->normalizes());
}

TEST_CASE("step 1 rejects a training set smaller than a batch", "[ilpo][step1]") {
  nets::LatentModel model = make_model(1, 2, 41);
  methods::Step1Trainer trainer(model, methods::Step1Options{});
  CHECK_THROWS_AS(trainer.fit(bimodal_world(10, 0.5, 42), {}), InputError);
}

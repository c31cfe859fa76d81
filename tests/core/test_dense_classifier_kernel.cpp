// The hand-written pass of BC's and BCO's networks against autograd: the same losses, the same
// gradients, the same training and the same predictions, and autograd wherever it cannot run.
#include <functional>
#include <memory>
#include <tuple>

#include <torch/torch.h>
#include <catch2/catch.hpp>

#include "core_test_utils.h"
#include "ilpo/common/seeding.h"
#include "ilpo/methods/bc/bc_policy.h"
#include "ilpo/methods/bco/bco_networks.h"
#include "ilpo/methods/common/classifier_trainer.h"
#include "ilpo/methods/common/dense_classifier_kernel.h"

using namespace ilpo;
using methods::ClassifierNetwork;
using methods::ClassifierTrainer;

namespace {

enum class Net { BcPolicy, BcoPolicy, InverseModel };

// One of the three networks, its standardiser fitted to `data`, initialised from `seed`.
struct TestNetwork {
  std::shared_ptr<torch::nn::Module> module;
  ClassifierNetwork network;
};

TestNetwork make_network(Net which, int64_t dims, int64_t actions, uint64_t seed,
                         const torch::Tensor& data) {
  torch::manual_seed(seed);
  methods::BcoNetworkOptions o;
  o.observation_shape = {dims};
  o.num_actions = actions;
  if (which == Net::BcPolicy) {
    methods::BcPolicyOptions b;
    b.observation_shape = {dims};
    b.num_actions = actions;
    methods::BcPolicy p(b);
    p->state_norm->fit(data);
    auto m = p.ptr();
    return {
        m, {m->parameters(), [m](const auto& in) { return m->forward(in[0]); }, m->dense_layout()}};
  }
  if (which == Net::BcoPolicy) {
    methods::BcoPolicy p(o);
    p->state_norm->fit(data);
    auto m = p.ptr();
    return {
        m, {m->parameters(), [m](const auto& in) { return m->forward(in[0]); }, m->dense_layout()}};
  }
  methods::InverseDynamics f(o);
  f->state_norm->fit(data);
  auto m = f.ptr();
  return {m,
          {m->parameters(), [m](const auto& in) { return m->forward(in[0], in[1]); },
           m->dense_layout()}};
}

methods::ClassifierTrainerOptions trainer_options(int64_t batch, bool hand_written) {
  methods::ClassifierTrainerOptions t;
  t.batch_size = batch;
  t.adam = {1e-3, 0.9, 0.999, 1e-8};
  t.seed = 3;
  t.hand_written_pass = hand_written;
  return t;
}

struct Case {
  Net net;
  int64_t dims, actions, batch;
};

// Labels that depend on the inputs, so that the networks have something to learn.
torch::Tensor labels_for(const torch::Tensor& s, int64_t actions) {
  return (s.sum(1) * 2.0).floor().remainder(actions).to(torch::kInt64);
}

}  // namespace

TEST_CASE("the dense classifier pass computes autograd's losses and gradients",
          "[bc][bco][kernel]") {
  // CartPole, Acrobot and MountainCar sizes, every network, and a batch that divides nothing.
  for (const Case c : {Case{Net::BcPolicy, 4, 2, 32}, Case{Net::BcoPolicy, 6, 3, 32},
                       Case{Net::InverseModel, 2, 3, 32}, Case{Net::InverseModel, 4, 2, 7},
                       Case{Net::BcPolicy, 6, 3, 7}}) {
    CAPTURE(static_cast<int>(c.net), c.dims, c.actions, c.batch);
    torch::manual_seed(1);
    const torch::Tensor s = 3.0 * torch::randn({c.batch, c.dims}) + 1.0,
                        s2 = s + 0.1 * torch::randn({c.batch, c.dims});
    const torch::Tensor y = labels_for(s2 - s, c.actions);
    std::vector<torch::Tensor> inputs{s};
    if (c.net == Net::InverseModel) inputs.push_back(s2);
    TestNetwork fused = make_network(c.net, c.dims, c.actions, 11, s);
    TestNetwork plain = make_network(c.net, c.dims, c.actions, 11, s);
    ClassifierTrainer fused_trainer(fused.network, trainer_options(c.batch, true));
    ClassifierTrainer plain_trainer(plain.network, trainer_options(c.batch, false));
    REQUIRE(fused_trainer.uses_hand_written_pass());
    REQUIRE_FALSE(plain_trainer.uses_hand_written_pass());
    // One update each from the same weights on the same rows: .grad() then holds its gradient.
    const double a = fused_trainer.train(inputs, y, 1, "test");
    const double b = plain_trainer.train(inputs, y, 1, "test");
    CHECK(a == Approx(b).epsilon(1e-6));
    CHECK(test::largest_relative_difference(*fused.module, *plain.module, /*gradients=*/true) <
          1e-5);
    // A real difference would show: every gradient is far from zero.
    for (const auto& p : fused.module->parameters())
      CHECK(p.grad().abs().sum().item<double>() > 1e-4);
  }
}

TEST_CASE("training and predicting with the dense classifier pass follow autograd",
          "[bc][bco][kernel]") {
  // One BLAS thread, as runs use (config `threads`): OpenBLAS's own pool (2 threads here unless
  // OPENBLAS_NUM_THREADS says otherwise) rounds some products differently, and 200 Adam updates
  // carry that to a 0.6% difference in the inverse model's parameters, past the tolerance below.
  ilpo::common::set_torch_threads(1);
  for (const Net net : {Net::BcoPolicy, Net::InverseModel}) {
    CAPTURE(static_cast<int>(net));
    torch::manual_seed(2);
    const torch::Tensor s = torch::randn({640, 6}), s2 = s + 0.2 * torch::randn({640, 6});
    const torch::Tensor y = labels_for(s2 - s, 3);
    std::vector<torch::Tensor> inputs{s};
    if (net == Net::InverseModel) inputs.push_back(s2);
    TestNetwork fused = make_network(net, 6, 3, 4, s);
    TestNetwork plain = make_network(net, 6, 3, 4, s);
    ClassifierTrainer fused_trainer(fused.network, trainer_options(32, true));
    ClassifierTrainer plain_trainer(plain.network, trainer_options(32, false));
    const double first_loss = fused_trainer.train(inputs, y, 20, "test");
    plain_trainer.train(inputs, y, 20, "test");
    const double fused_loss = fused_trainer.train(inputs, y, 180, "test");
    const double plain_loss = plain_trainer.train(inputs, y, 180, "test");
    CHECK(fused_loss < first_loss);  // it learned
    CHECK(fused_loss == Approx(plain_loss).epsilon(1e-3));
    CHECK(test::largest_relative_difference(*fused.module, *plain.module, /*gradients=*/false) <
          1e-4);

    // Predictions on rows it did not train on, through the pass and through LibTorch, for the
    // same weights; 700 rows span two full chunks of the pass and a partial one.
    const torch::Tensor t = torch::randn({700, 6}), t2 = t + 0.2 * torch::randn({700, 6});
    std::vector<torch::Tensor> test_inputs{t};
    if (net == Net::InverseModel) test_inputs.push_back(t2);
    const torch::Tensor ours = fused_trainer.predict(test_inputs);
    const torch::Tensor theirs = methods::predicted_classes(fused.network.logits, test_inputs);
    CHECK(methods::agreement(ours, theirs) >= 0.999);  // rounding may flip an exact near-tie
    CHECK(ours.max().item<int64_t>() > 0);             // not a constant answer
  }
}

TEST_CASE("the dense classifier pass is refused where it cannot train the network",
          "[bc][bco][kernel]") {
  // Conv encoders have no dense layout; the trainer then uses autograd.
  methods::BcPolicyOptions conv;
  conv.kind = nets::NetKind::Conv;
  conv.observation_shape = {3, 64, 64};
  methods::BcPolicy image_policy(conv);
  CHECK_FALSE(image_policy->dense_layout().has_value());

  const torch::Tensor s = torch::randn({64, 4});
  TestNetwork net = make_network(Net::BcPolicy, 4, 2, 1, s);
  // A layout whose last layer is not the network's own (same shapes) would leave fc_out's
  // gradient stale: autograd instead.
  ClassifierNetwork foreign = net.network;
  torch::nn::Linear stranger(256, 2);
  stranger->weight.mutable_grad() = torch::zeros_like(stranger->weight);
  stranger->bias.mutable_grad() = torch::zeros_like(stranger->bias);
  foreign.dense->head.back() = {stranger->weight, stranger->bias, false};
  CHECK_FALSE(ClassifierTrainer(foreign, trainer_options(32, true)).uses_hand_written_pass());

  // Inputs the pass cannot read (not contiguous here) are trained through autograd instead,
  // exactly as with the pass switched off.
  const torch::Tensor strided = torch::randn({64, 8}).narrow(1, 0, 4);
  REQUIRE_FALSE(strided.is_contiguous());
  TestNetwork one = make_network(Net::BcPolicy, 4, 2, 1, s),
              two = make_network(Net::BcPolicy, 4, 2, 1, s);
  ClassifierTrainer with_pass(one.network, trainer_options(32, true));
  ClassifierTrainer without(two.network, trainer_options(32, false));
  REQUIRE(with_pass.uses_hand_written_pass());
  CHECK(with_pass.train({strided}, labels_for(strided, 2), 2, "test") ==
        without.train({strided}, labels_for(strided, 2), 2, "test"));
  CHECK_THROWS_AS(methods::DenseClassifierKernel(nets::DenseClassifierLayout{}, 32),
                  std::invalid_argument);
}

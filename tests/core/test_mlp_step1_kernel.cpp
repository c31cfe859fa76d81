// The hand-written MLP step-1 pass against autograd: the same losses, the same gradients, the
// same training, and autograd for every model it does not cover.
#include <tuple>

#include <torch/torch.h>
#include <catch2/catch.hpp>

#include "core_test_utils.h"
#include "ilpo/common/flat_adam.h"
#include "ilpo/methods/ilpo/mlp_step1_kernel.h"
#include "ilpo/methods/ilpo/step1_trainer.h"

using namespace ilpo;

namespace {

nets::LatentModel kernel_test_model(int64_t dims, int64_t latents, uint64_t seed,
                                    bool split_first_layer = true) {
  torch::manual_seed(seed);
  nets::LatentModelOptions o;
  o.observation_shape = {dims};
  o.latents = latents;
  o.split_first_layer = split_first_layer;
  return nets::LatentModel(o);
}

methods::Step1Trainer kernel_test_trainer(const nets::LatentModel& model, bool fused) {
  methods::Step1Options o;
  o.fused_mlp_kernel = fused;
  return methods::Step1Trainer(model, o);
}

}  // namespace

TEST_CASE("the MLP kernel's losses and gradients equal autograd's", "[ilpo][step1][kernel]") {
  // CartPole, Acrobot and MountainCar sizes, and a batch that is not a multiple of anything.
  for (const auto& [dims, latents, batch] :
       {std::tuple<int64_t, int64_t, int64_t>{4, 2, 32}, {6, 3, 32}, {2, 3, 32}, {4, 5, 7}}) {
    CAPTURE(dims, latents, batch);
    nets::LatentModel fused_model = kernel_test_model(dims, latents, 11);
    nets::LatentModel plain_model = kernel_test_model(dims, latents, 11);
    methods::Step1Trainer fused = kernel_test_trainer(fused_model, true);
    methods::Step1Trainer plain = kernel_test_trainer(plain_model, false);
    REQUIRE(methods::MlpStep1Kernel::supports(*fused_model));
    torch::manual_seed(5);
    const torch::Tensor s = torch::randn({batch, dims}), d = 0.3 * torch::randn({batch, dims});
    // One step each from the same weights: afterwards .grad() holds that step's gradients.
    const methods::Step1Losses a = fused.step(s, d), b = plain.step(s, d);
    CHECK(a.l_min.item<double>() == Approx(b.l_min.item<double>()).epsilon(1e-5));
    CHECK(a.l_exp.item<double>() == Approx(b.l_exp.item<double>()).epsilon(1e-5));
    CHECK(test::largest_relative_difference(*fused_model, *plain_model, /*gradients=*/true) < 1e-5);
    // A real difference would show: the gradients are far from zero everywhere.
    CHECK(fused_model->named_parameters()["policy.fc.weight"].grad().abs().sum().item<double>() >
          1e-3);
  }
}

TEST_CASE("training with the MLP kernel follows training with autograd", "[ilpo][step1][kernel]") {
  nets::LatentModel fused_model = kernel_test_model(6, 3, 3);
  nets::LatentModel plain_model = kernel_test_model(6, 3, 3);
  methods::Step1Trainer fused = kernel_test_trainer(fused_model, true);
  methods::Step1Trainer plain = kernel_test_trainer(plain_model, false);
  torch::manual_seed(9);
  const torch::Tensor s = torch::randn({320, 6});
  // Two modes, so that the winning latent differs from row to row.
  const torch::Tensor d = torch::where(torch::rand({320, 1}) < 0.5, s * 0.1, -s * 0.2);
  double first = 0.0, last = 0.0;
  for (int epoch = 0; epoch < 10; ++epoch)
    for (int64_t b = 0; b < 10; ++b) {
      const torch::Tensor sb = s.narrow(0, 32 * b, 32), db = d.narrow(0, 32 * b, 32);
      const double l = fused.step(sb, db).l_min.item<double>();
      plain.step(sb, db);
      if (epoch == 0 && b == 0) first = l;
      last = l;
    }
  CHECK(last < 0.8 * first);  // it trained (0.56x here)
  CHECK(test::largest_relative_difference(*fused_model, *plain_model, /*gradients=*/false) < 1e-4);
}

TEST_CASE("models the MLP kernel does not cover train through autograd", "[ilpo][step1][kernel]") {
  nets::LatentModel concatenated = kernel_test_model(4, 2, 1, /*split_first_layer=*/false);
  common::FlatAdam adam_a(concatenated->parameters(), {});
  CHECK_FALSE(methods::MlpStep1Kernel::supports(*concatenated));
  // Before an optimiser has given the parameters their gradient buffers there is nowhere to write.
  nets::LatentModel bare = kernel_test_model(4, 2, 1);
  CHECK_FALSE(methods::MlpStep1Kernel::supports(*bare));
  common::FlatAdam adam_b(bare->parameters(), {});
  CHECK(methods::MlpStep1Kernel::supports(*bare));
  CHECK_THROWS_AS(methods::MlpStep1Kernel(*concatenated, 32), std::invalid_argument);
  nets::LatentModelOptions authors = concatenated->options();
  authors.split_first_layer = true;
  authors.state_action_layer = true;
  nets::LatentModel extra_layer(authors);
  common::FlatAdam adam_c(extra_layer->parameters(), {});
  CHECK_FALSE(methods::MlpStep1Kernel::supports(*extra_layer));
  // A trainer on an unsupported model still trains.
  nets::LatentModel other = kernel_test_model(4, 2, 2, false);
  methods::Step1Trainer trainer = kernel_test_trainer(other, true);
  const methods::Step1Losses l = trainer.step(torch::randn({32, 4}), torch::randn({32, 4}));
  CHECK(std::isfinite(l.l_min.item<double>()));
}

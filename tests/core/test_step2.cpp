// ILPO step 2: closest-latent labels, their diagnostic agreement, and the remapping learner.
#include <cmath>
#include <memory>
#include <stdexcept>

#include <torch/torch.h>
#include <catch2/catch.hpp>

#include "ilpo/common/seeding.h"
#include "ilpo/methods/ilpo/checkpoint_policy.h"
#include "ilpo/methods/ilpo/latent_labeling.h"
#include "ilpo/methods/ilpo/remap_learner.h"

using namespace ilpo;

namespace {

// A latent model whose generator predicts Δ = +1 for latent 0 and Δ = -1 for latent 1 on a 1-D
// state, whatever the state: every weight zero except the output bias, which the latent picks
// through fc_hidden_latent.
nets::LatentModel two_move_model() {
  nets::LatentModelOptions o;
  o.observation_shape = {1};
  o.latents = 2;
  nets::LatentModel model(o);
  torch::NoGradGuard no_grad;
  for (auto& p : model->parameters()) p.zero_();
  auto params = model->named_parameters();
  // latent embedding = lrelu(W_latent^T + b): latent 0 -> unit 0 = 1, latent 1 -> unit 1 = 1.
  params["generator.fc_latent.weight"][0][0] = 1.0f;
  params["generator.fc_latent.weight"][1][1] = 1.0f;
  // hidden unit 0 copies latent unit 0, hidden unit 1 copies latent unit 1.
  params["generator.fc_hidden_latent.weight"][0][0] = 1.0f;
  params["generator.fc_hidden_latent.weight"][1][1] = 1.0f;
  // output = hidden0 - hidden1.
  params["generator.fc_out.weight"][0][0] = 1.0f;
  params["generator.fc_out.weight"][0][1] = -1.0f;
  return model;
}

// A vector remap π_ξ(a | z, s) and its learner, seeded.
struct RemapUnderTest {
  nets::ActionRemap remap{nullptr};
  std::unique_ptr<methods::RemapLearner> learner;
};
RemapUnderTest vector_remap(int64_t dims, int64_t latents, int64_t actions, uint64_t seed) {
  nets::ActionRemapOptions ro;
  ro.observation_shape = {dims};
  ro.latents = latents;
  ro.num_actions = actions;
  RemapUnderTest r;
  r.remap = nets::ActionRemap(ro);
  methods::RemapLearnerOptions lo;
  lo.seed = seed;
  r.learner = std::make_unique<methods::RemapLearner>(r.remap, lo);
  return r;
}

}  // namespace

TEST_CASE("the closest latent is the one whose predicted next state is nearest", "[ilpo][step2]") {
  nets::LatentModel model = two_move_model();
  const torch::Tensor s = torch::tensor({0.0f, 3.0f, -2.0f, 5.0f}).view({4, 1});
  const torch::Tensor s2 = torch::tensor({0.9f, 2.2f, -1.5f, 5.1f}).view({4, 1});
  {
    torch::NoGradGuard no_grad;
    const auto deltas = model->forward(s).deltas;
    REQUIRE((deltas.select(1, 0) - 1.0).abs().max().item<double>() < 1e-6);
    REQUIRE((deltas.select(1, 1) + 1.0).abs().max().item<double>() < 1e-6);
  }
  const torch::Tensor z = methods::closest_latents(*model, s, s2, methods::LabelDistance::State);
  CHECK(z.dtype() == torch::kInt64);
  CHECK(z.equal(torch::tensor({0, 1, 0, 0}, torch::kInt64)));
  // The embedding distance runs and returns one label per row in range.
  const torch::Tensor ze =
      methods::closest_latents(*model, s, s2, methods::LabelDistance::Embedding);
  CHECK(ze.sizes() == torch::IntArrayRef({4}));
  CHECK(ze.ge(0).all().item<bool>());
  CHECK(ze.lt(2).all().item<bool>());
}

TEST_CASE("label agreement uses the best latent-to-action map", "[ilpo][step2]") {
  // latent 0 mostly action 2, latent 1 always action 0, latent 2 unused.
  const torch::Tensor z = torch::tensor({0, 0, 0, 1, 1, 0}, torch::kInt64);
  const torch::Tensor a = torch::tensor({2, 2, 1, 0, 0, 2}, torch::kInt64);
  const auto r = methods::label_agreement(z, a, 3, 3);
  CHECK(r.rows == 6);
  CHECK(r.agreement == Approx(5.0 / 6.0));
  CHECK(r.chance == Approx(3.0 / 6.0));  // action 2 in 3 of the 6 rows
  CHECK(r.latent_to_action == std::vector<int64_t>{2, 0, -1});
  CHECK(r.counts[0 * 3 + 2] == 3);
  // I(z; a) / H(a) = 1 - H(a | z) / H(a): latent 1 leaves no doubt, latent 0 leaves (3/4, 1/4).
  const auto entropy = [](std::vector<double> p) {
    double h = 0.0;
    for (const double q : p) h -= q * std::log(q);
    return h;
  };
  CHECK(r.information ==
        Approx(1.0 - 4.0 / 6.0 * entropy({0.75, 0.25}) / entropy({2.0 / 6, 1.0 / 6, 3.0 / 6})));
  // Labels independent of the action carry nothing; labels equal to it carry everything.
  const torch::Tensor half = torch::tensor({0, 1, 0, 1}, torch::kInt64);
  const torch::Tensor pairs = torch::tensor({0, 0, 1, 1}, torch::kInt64);
  CHECK(methods::label_agreement(half, pairs, 2, 2).information == Approx(0.0).margin(1e-12));
  CHECK(methods::label_agreement(pairs, pairs, 2, 2).information == Approx(1.0));
  // One action in every row: nothing to explain, so nothing explained.
  CHECK(methods::label_agreement(half, torch::zeros({4}, torch::kInt64), 2, 2).information == 0.0);
  CHECK(methods::label_agreement(torch::empty({0}, torch::kInt64), torch::empty({0}, torch::kInt64),
                                 2, 2)
            .agreement == 0.0);
}

TEST_CASE("the remapping learner recovers a permuted latent-to-action map",
          "[ilpo][step2][learning]") {
  common::set_torch_threads(1);
  torch::manual_seed(5);
  const std::vector<int64_t> perm{2, 0, 3, 1};
  RemapUnderTest r = vector_remap(4, 4, 4, 6);
  nets::ActionRemap& remap = r.remap;
  methods::RemapLearner& learner = *r.learner;
  const methods::RemapLearnerOptions lo;
  envs::Rng rng(7);
  std::optional<double> first_loss, last_loss;
  for (int t = 0; t < 400; ++t) {
    const int64_t z = rng.uniform_int(4);
    learner.add(torch::randn({4}), z, perm[static_cast<size_t>(z)]);
    const auto loss = learner.update();
    CHECK(loss.has_value() == (t + 1 >= lo.batch_size));
    if (loss && !first_loss) first_loss = loss;
    if (loss) last_loss = loss;
  }
  CHECK(learner.size() == 400);
  CHECK(learner.updates() == 400 - lo.batch_size + 1);
  CHECK(*last_loss < 0.2 * *first_loss);
  torch::NoGradGuard no_grad;
  const torch::Tensor s = torch::randn({200, 4});
  const torch::Tensor z = torch::randint(0, 4, {200}, torch::kInt64);
  const torch::Tensor expected = torch::tensor(perm, torch::kInt64).index_select(0, z);
  const double accuracy =
      remap->forward(s, z).argmax(1).eq(expected).to(torch::kFloat64).mean().item<double>();
  CHECK(accuracy > 0.97);
}

TEST_CASE("row weights decide which action the remap learns for an ambiguous latent",
          "[ilpo][step2][learning]") {
  // One state and one latent, action 0 in 90 rows and action 1 in 10: the plain loss learns the
  // majority, and weights of 1 and 20 (a greedy action against a rarely explored one under
  // remap_importance_weights) learn action 1.
  common::set_torch_threads(1);
  const auto learned_action = [](bool weighted) {
    torch::manual_seed(8);
    RemapUnderTest r = vector_remap(3, 2, 2, 9);
    methods::RemapLearner& learner = *r.learner;
    const torch::Tensor s = torch::tensor({0.5f, -1.0f, 2.0f});
    for (int i = 0; i < 100; ++i) {
      const int64_t action = i % 10 == 0 ? 1 : 0;
      learner.add(s, 1, action, weighted && action == 1 ? 20.0 : 1.0);
    }
    for (int i = 0; i < 300; ++i) learner.update();
    torch::NoGradGuard no_grad;
    const torch::Tensor logits =
        r.remap->forward(s.unsqueeze(0), torch::tensor({int64_t{1}}, torch::kInt64));
    return logits.argmax(1).item<int64_t>();
  };
  CHECK(learned_action(false) == 0);
  CHECK(learned_action(true) == 1);

  nets::ActionRemapOptions ro;
  ro.observation_shape = {3};
  methods::RemapLearner learner(nets::ActionRemap(ro), methods::RemapLearnerOptions{});
  CHECK_THROWS_AS(learner.add(torch::zeros({3}), 0, 0, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(learner.add(torch::zeros({3}), 0, 0, std::nan("")), std::invalid_argument);
}

TEST_CASE("the greedy action follows the likeliest latent or the mixture over latents",
          "[ilpo][step2]") {
  torch::manual_seed(5);
  nets::LatentModelOptions mo;
  mo.observation_shape = {3};
  mo.latents = 4;
  nets::LatentModel model(mo);
  RemapUnderTest r = vector_remap(3, 4, 5, 0);
  torch::NoGradGuard no_grad;
  const torch::Tensor s = torch::randn({8, 3});
  const torch::Tensor latent_logits = model->policy_logits(s);
  const torch::Tensor z_star = latent_logits.argmax(1);
  CHECK(torch::equal(
      methods::ilpo_action_scores(*model, *r.remap, s, methods::LatentActing::ArgmaxLatent),
      r.remap->forward(s, z_star)));
  // Σ_z π(z|s) π_ξ(a | z, s), latent by latent.
  const torch::Tensor pi = torch::softmax(latent_logits, 1);
  torch::Tensor mixture = torch::zeros({8, 5});
  for (int64_t z = 0; z < 4; ++z)
    mixture += pi.select(1, z).unsqueeze(1) *
               torch::softmax(r.remap->forward(s, torch::full({8}, z, torch::kInt64)), 1);
  const torch::Tensor marginal =
      methods::ilpo_action_scores(*model, *r.remap, s, methods::LatentActing::Marginal);
  CHECK((marginal - mixture).abs().max().item<double>() < 1e-6);
  CHECK(torch::equal(
      methods::greedy_ilpo_actions(*model, *r.remap, s, methods::LatentActing::Marginal),
      mixture.argmax(1)));
  CHECK(methods::parse_latent_acting("marginal") == methods::LatentActing::Marginal);
  CHECK_THROWS_AS(methods::parse_latent_acting("sample"), InputError);
}

TEST_CASE("the remapping buffer keeps what it was given", "[ilpo][step2]") {
  nets::ActionRemapOptions ro;
  ro.observation_shape = {2};
  methods::RemapLearner learner(nets::ActionRemap(ro), methods::RemapLearnerOptions{});
  learner.add(torch::tensor({1.0f, 2.0f}), 1, 0);
  learner.add(torch::tensor({3.0f, 4.0f}).view({1, 2}), 0, 1);
  CHECK_FALSE(learner.update().has_value());
  CHECK(learner.states().equal(torch::tensor({1.0f, 2.0f, 3.0f, 4.0f}).view({2, 2})));
  CHECK(learner.latents().equal(torch::tensor({1, 0}, torch::kInt64)));
  CHECK(learner.actions().equal(torch::tensor({0, 1}, torch::kInt64)));
  CHECK_THROWS(learner.add(torch::zeros({3}), 0, 0));
}

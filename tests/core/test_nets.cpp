// Shapes and functional identities of the networks in ilpo/nets/.
#include <torch/torch.h>
#include <catch2/catch.hpp>
#include <cmath>

#include "base/input_error.h"
#include "ilpo/nets/action_remap.h"
#include "ilpo/nets/latent_model.h"
#include "ilpo/nets/mlp_encoder.h"
#include "ilpo/nets/mlp_generator.h"
#include "ilpo/nets/standardizer.h"
#include "ilpo/nets/weight_init.h"

using namespace ilpo;

namespace {

nets::LatentModelOptions small_model(int64_t dims, int64_t latents) {
  nets::LatentModelOptions o;
  o.observation_shape = {dims};
  o.latents = latents;
  return o;
}

double max_abs_diff(const torch::Tensor& a, const torch::Tensor& b) {
  return (a - b).abs().max().item<double>();
}

}  // namespace

TEST_CASE("every network has the documented output shapes", "[nets]") {
  torch::manual_seed(0);
  const int64_t batch = 5, dims = 6, latents = 3, actions = 4;
  const torch::Tensor s = torch::randn({batch, dims});

  nets::EncoderOptions eo;
  eo.input_shape = {dims};
  nets::Encoder encoder = nets::make_encoder(eo);
  CHECK(encoder->forward(s).sizes() == torch::IntArrayRef({batch, 256}));
  CHECK(encoder->embedding_size() == 256);

  nets::GeneratorOptions go;
  go.latents = latents;
  go.output_shape = {dims};
  nets::Generator generator = nets::make_generator(go);
  CHECK(generator->forward(torch::randn({batch, 256})).sizes() ==
        torch::IntArrayRef({batch, latents, dims}));

  nets::LatentPolicyHead head(nets::LatentPolicyHeadOptions{256, latents, 0.2});
  CHECK(head(torch::randn({batch, 256})).sizes() == torch::IntArrayRef({batch, latents}));

  nets::LatentModel model(small_model(dims, latents));
  const nets::LatentModelOutput out = model->forward(s);
  CHECK(out.embedding.sizes() == torch::IntArrayRef({batch, 256}));
  CHECK(out.deltas.sizes() == torch::IntArrayRef({batch, latents, dims}));
  CHECK(out.logits.sizes() == torch::IntArrayRef({batch, latents}));
  CHECK(model->policy_logits(s).sizes() == torch::IntArrayRef({batch, latents}));

  nets::ActionRemapOptions ro;
  ro.observation_shape = {dims};
  ro.latents = latents;
  ro.num_actions = actions;
  nets::ActionRemap remap(ro);
  const torch::Tensor z = torch::tensor({0, 1, 2, 1, 0}, torch::kInt64);
  CHECK(remap->forward(s, z).sizes() == torch::IntArrayRef({batch, actions}));
}

TEST_CASE("the paper's layer sizes", "[nets]") {
  nets::LatentModel model(small_model(4, 2));
  std::map<std::string, std::vector<int64_t>> sizes;
  for (const auto& p : model->named_parameters()) sizes[p.key()] = p.value().sizes().vec();
  CHECK(sizes.at("encoder.fc1.weight") == std::vector<int64_t>{128, 4});
  CHECK(sizes.at("encoder.fc2.weight") == std::vector<int64_t>{256, 128});
  CHECK(sizes.at("generator.fc_latent.weight") == std::vector<int64_t>{256, 2});
  CHECK(sizes.at("generator.fc_hidden_state.weight") == std::vector<int64_t>{128, 256});
  CHECK(sizes.at("generator.fc_hidden_latent.weight") == std::vector<int64_t>{128, 256});
  CHECK(sizes.at("generator.fc_out.weight") == std::vector<int64_t>{4, 128});
  CHECK(sizes.at("policy.fc.weight") == std::vector<int64_t>{2, 256});
  CHECK(sizes.count("generator.fc_hidden_latent.bias") == 0);  // the first layer has one bias
  CHECK(sizes.size() == 13);

  nets::ActionRemapOptions ro;
  ro.observation_shape = {4};
  ro.num_actions = 3;
  nets::ActionRemap remap(ro);
  std::map<std::string, std::vector<int64_t>> rs;
  for (const auto& p : remap->named_parameters()) rs[p.key()] = p.value().sizes().vec();
  CHECK(rs.at("encoder.fc1.weight") == std::vector<int64_t>{128, 4});
  CHECK(rs.at("fc_latent.weight") == std::vector<int64_t>{256, 2});
  CHECK(rs.at("fc1.weight") == std::vector<int64_t>{64, 512});
  CHECK(rs.at("fc2.weight") == std::vector<int64_t>{32, 64});
  CHECK(rs.at("fc_out.weight") == std::vector<int64_t>{3, 32});
}

TEST_CASE("the batched generator equals the paper's per-latent concatenation", "[nets]") {
  torch::manual_seed(1);
  const int64_t batch = 7, dims = 3, latents = 4;
  nets::GeneratorOptions go;
  go.latents = latents;
  go.output_shape = {dims};
  nets::MlpGenerator split(go);
  go.split_first_layer = false;
  nets::MlpGenerator concat(go);
  torch::NoGradGuard no_grad;
  for (const auto& p : split->named_parameters())
    concat->named_parameters()[p.key()].copy_(p.value());
  const torch::Tensor e = torch::randn({batch, 256});
  const torch::Tensor a = split->forward(e), b = concat->forward(e);
  CHECK(max_abs_diff(a, b) < 1e-5);

  // One latent at a time, written as the paper draws it: one-hot z -> FC, concat, lrelu, ...
  const auto params = split->named_parameters();
  const torch::Tensor w_hidden =
      torch::cat({params["fc_hidden_state.weight"], params["fc_hidden_latent.weight"]}, 1);
  for (int64_t z = 0; z < latents; ++z) {
    const torch::Tensor onehot =
        torch::one_hot(torch::full({batch}, z, torch::kInt64), latents).to(torch::kFloat32);
    const torch::Tensor latent =
        torch::linear(onehot, params["fc_latent.weight"], params["fc_latent.bias"]);
    const torch::Tensor h = torch::leaky_relu(torch::cat({e, latent}, 1), 0.2);
    const torch::Tensor h2 =
        torch::leaky_relu(torch::linear(h, w_hidden, params["fc_hidden_state.bias"]), 0.2);
    const torch::Tensor expected =
        torch::linear(h2, params["fc_out.weight"], params["fc_out.bias"]);
    CHECK(max_abs_diff(a.select(1, z), expected) < 1e-5);
  }
}

TEST_CASE("the action remap equals its one-hot formulation", "[nets]") {
  torch::manual_seed(2);
  nets::ActionRemapOptions ro;
  ro.observation_shape = {5};
  ro.latents = 3;
  ro.num_actions = 2;
  nets::ActionRemap remap(ro);
  torch::NoGradGuard no_grad;
  const torch::Tensor s = torch::randn({6, 5});
  const torch::Tensor z = torch::tensor({2, 0, 1, 1, 2, 0}, torch::kInt64);
  auto p = remap->named_parameters();
  const torch::Tensor latent = torch::linear(torch::one_hot(z, 3).to(torch::kFloat32),
                                             p["fc_latent.weight"], p["fc_latent.bias"]);
  const torch::Tensor h =
      torch::leaky_relu(torch::cat({remap->encoder->forward(s), latent}, 1), 0.2);
  const torch::Tensor h1 = torch::leaky_relu(torch::linear(h, p["fc1.weight"], p["fc1.bias"]), 0.2);
  const torch::Tensor expected = torch::linear(torch::linear(h1, p["fc2.weight"], p["fc2.bias"]),
                                               p["fc_out.weight"], p["fc_out.bias"]);
  CHECK(max_abs_diff(remap->forward(s, z), expected) < 1e-5);
  // All latents at once: row [b][k] is forward's for (s_b, k).
  const torch::Tensor all = remap->all_latent_logits(s);
  REQUIRE(all.sizes() == torch::IntArrayRef({6, 3, 2}));
  for (int64_t k = 0; k < 3; ++k)
    CHECK(max_abs_diff(all.select(1, k), remap->forward(s, torch::full({6}, k, torch::kInt64))) <
          1e-6);
}

TEST_CASE("network kinds parse, and each variant rejects the other's observations", "[nets]") {
  CHECK(nets::parse_net_kind("conv") == nets::NetKind::Conv);
  CHECK_THROWS_AS(nets::parse_net_kind("resnet"), InputError);
  nets::EncoderOptions image_mlp;
  image_mlp.input_shape = {3, 64, 64};
  CHECK_THROWS_AS(nets::make_encoder(image_mlp), InputError);
  nets::EncoderOptions vector_conv;
  vector_conv.kind = nets::NetKind::Conv;
  vector_conv.input_shape = {4};
  CHECK_THROWS_AS(nets::make_encoder(vector_conv), InputError);
}

TEST_CASE("the standardizer is the identity until fitted and inverts exactly", "[nets]") {
  torch::manual_seed(3);
  nets::Standardizer norm(nets::StandardizerOptions{3});
  const torch::Tensor x = torch::randn({100, 3}) * torch::tensor({1.0f, 10.0f, 0.1f}) +
                          torch::tensor({5.0f, -2.0f, 0.0f});
  CHECK(max_abs_diff(norm(x), x) == 0.0);
  norm->fit(x);
  const torch::Tensor y = norm(x);
  CHECK(max_abs_diff(y.mean(0), torch::zeros({3})) < 1e-5);
  CHECK(max_abs_diff(y.std(0, /*unbiased=*/false), torch::ones({3})) < 1e-4);
  CHECK(max_abs_diff(norm->inverse(y), x) < 1e-4);
  // Leading dimensions are free: B x Z x D deltas use the same statistics.
  CHECK(max_abs_diff(norm(x.view({20, 5, 3})).view({100, 3}), y) < 1e-6);
  // A constant column gets the std floor instead of a division by zero.
  nets::Standardizer constant(nets::StandardizerOptions{2});
  constant->fit(torch::ones({10, 2}));
  CHECK(torch::isfinite(constant(torch::ones({1, 2}))).all().item<bool>());
}

TEST_CASE("the authors' generator has a linear state-action layer after the concatenation",
          "[nets]") {
  torch::manual_seed(2);
  const int64_t batch = 5, dims = 3, latents = 3;
  nets::GeneratorOptions go;
  go.latents = latents;
  go.output_shape = {dims};
  go.state_action_layer = true;
  nets::MlpGenerator g(go);
  const auto params = g->named_parameters();
  REQUIRE(params.contains("fc_state_action_out.weight"));
  CHECK(params["fc_hidden_state.weight"].sizes() == torch::IntArrayRef({256, 256}));
  CHECK(params["fc_state_action_out.weight"].sizes() == torch::IntArrayRef({128, 256}));
  torch::NoGradGuard no_grad;
  const torch::Tensor e = torch::randn({batch, 256});
  const torch::Tensor all = g->forward(e);
  CHECK(all.sizes() == torch::IntArrayRef({batch, latents, dims}));
  // As the authors' code draws it: [lrelu(E), lrelu(FC(z))] -> FC (linear) -> lrelu -> FC ->
  // lrelu -> FC(D).
  const torch::Tensor w_sa =
      torch::cat({params["fc_hidden_state.weight"], params["fc_hidden_latent.weight"]}, 1);
  for (int64_t z = 0; z < latents; ++z) {
    const torch::Tensor onehot =
        torch::one_hot(torch::full({batch}, z, torch::kInt64), latents).to(torch::kFloat32);
    const torch::Tensor latent = torch::leaky_relu(
        torch::linear(onehot, params["fc_latent.weight"], params["fc_latent.bias"]), 0.2);
    const torch::Tensor sa = torch::linear(torch::cat({torch::leaky_relu(e, 0.2), latent}, 1), w_sa,
                                           params["fc_hidden_state.bias"]);
    const torch::Tensor h = torch::leaky_relu(
        torch::linear(torch::leaky_relu(sa, 0.2), params["fc_state_action_out.weight"],
                      params["fc_state_action_out.bias"]),
        0.2);
    const torch::Tensor expected = torch::linear(h, params["fc_out.weight"], params["fc_out.bias"]);
    CHECK(max_abs_diff(all.select(1, z), expected) < 1e-5);
  }
  // decode() gives forward()'s values for chosen latents.
  const torch::Tensor chosen = torch::tensor({2, 0, 1, 1, 2}, torch::kInt64).view({batch, 1});
  CHECK(max_abs_diff(
            g->decode(e, chosen).squeeze(1),
            all.gather(1, chosen.view({batch, 1, 1}).expand({batch, 1, dims})).squeeze(1)) < 1e-5);
}

TEST_CASE("the authors' initialisation: Glorot-uniform weights of the whole layer, zero biases",
          "[nets]") {
  torch::manual_seed(3);
  nets::LatentModelOptions o = small_model(4, 3);
  nets::LatentModel model(o);
  nets::initialize_weights(*model, nets::WeightInit::Authors);
  for (const auto& p : model->named_parameters()) {
    INFO(p.key());
    if (p.key().find("bias") != std::string::npos) CHECK(p.value().abs().max().item<double>() == 0);
  }
  const auto params = model->named_parameters();
  // encoder.fc1: 4 -> 128; its largest weight approaches sqrt(6 / 132) and never passes it.
  const double fc1_max = params["encoder.fc1.weight"].abs().max().item<double>();
  CHECK(fc1_max <= std::sqrt(6.0 / 132.0));
  CHECK(fc1_max > 0.9 * std::sqrt(6.0 / 132.0));
  // The generator's first layer is one layer of fan-in 256 + 256 stored as two blocks.
  const double bound = std::sqrt(6.0 / (512.0 + 128.0));
  for (const char* block :
       {"generator.fc_hidden_state.weight", "generator.fc_hidden_latent.weight"}) {
    const double m = params[block].abs().max().item<double>();
    CHECK(m <= bound);
    CHECK(m > 0.9 * bound);
  }
  // Default leaves the weights as LibTorch drew them.
  torch::manual_seed(3);
  nets::LatentModel a(o);
  torch::manual_seed(3);
  nets::LatentModel b(o);
  nets::initialize_weights(*b, nets::WeightInit::Default);
  CHECK(torch::equal(a->named_parameters()["encoder.fc1.weight"],
                     b->named_parameters()["encoder.fc1.weight"]));
  CHECK(nets::parse_weight_init("authors") == nets::WeightInit::Authors);
  CHECK_THROWS_AS(nets::parse_weight_init("he"), InputError);
}

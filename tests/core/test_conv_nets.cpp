// The conv/deconv networks of the paper's image experiments: layer geometry at 64 and 128, output
// shapes of E_p, G, π(z|s) and π(a|z, s), gradients reaching every parameter, and closest-latent
// labelling in embedding space.
#include <chrono>

#include <torch/torch.h>
#include <catch2/catch.hpp>

#include "base/input_error.h"
#include "ilpo/methods/ilpo/latent_labeling.h"
#include "ilpo/methods/ilpo/step1_trainer.h"
#include "ilpo/nets/action_remap.h"
#include "ilpo/nets/conv_layout.h"
#include "ilpo/nets/latent_model.h"

#include "core_test_utils.h"

using namespace ilpo;

namespace {

nets::LatentModelOptions conv_model(int64_t side, int64_t latents) {
  nets::LatentModelOptions o;
  o.kind = nets::NetKind::Conv;
  o.observation_shape = {3, side, side};
  o.latents = latents;
  o.latent_embedding = 120;
  return o;
}

}  // namespace

TEST_CASE("conv stacks follow the paper's widths and halve the image to 2 x 2", "[conv]") {
  CHECK(nets::default_conv_channels(128, 128) == std::vector<int64_t>{30, 60, 120, 120, 120, 120});
  CHECK(nets::default_conv_channels(64, 64) == std::vector<int64_t>{30, 60, 120, 120, 120});
  const nets::ConvLayout l128 = nets::conv_layout({3, 128, 128}, {}, "test");
  CHECK(l128.embedding_shape == std::vector<int64_t>{120, 2, 2});
  CHECK(l128.decoder_channels() == std::vector<int64_t>{120, 120, 120, 60, 30, 3});
  // BCO's smaller image embedding: Conv15 -> lrelu -> Conv30.
  const nets::ConvLayout small = nets::conv_layout({3, 64, 64}, {15, 30}, "test");
  CHECK(small.embedding_shape == std::vector<int64_t>{30, 16, 16});
  CHECK_THROWS_AS(nets::default_conv_channels(96, 96), InputError);
  CHECK_THROWS_AS(nets::conv_layout({3, 12, 12}, {8, 8, 8}, "test"), InputError);
  CHECK_THROWS_AS(nets::conv_layout({64, 64}, {}, "test"), InputError);
}

TEST_CASE("conv E_p, G, pi(z|s) and pi(a|z,s) have the documented shapes at 64 and 128", "[conv]") {
  torch::manual_seed(0);
  for (const int64_t side : {64, 128}) {
    const int64_t batch = 2, latents = 5, actions = 7;
    nets::LatentModel model(conv_model(side, latents));
    const torch::Tensor s = torch::rand({batch, 3, side, side});
    const nets::LatentModelOutput out = model->forward(s);
    CHECK(model->encoder->embedding_size() == 120 * 2 * 2);
    CHECK(out.embedding.sizes() == torch::IntArrayRef({batch, 480}));
    CHECK(out.deltas.sizes() == torch::IntArrayRef({batch, latents, 3, side, side}));
    CHECK(out.logits.sizes() == torch::IntArrayRef({batch, latents}));
    CHECK(model->predicted_next_states(s, out.deltas).sizes() == out.deltas.sizes());

    nets::ActionRemapOptions ro;
    ro.kind = nets::NetKind::Conv;
    ro.observation_shape = {3, side, side};
    ro.latents = latents;
    ro.num_actions = actions;
    ro.latent_embedding = 120;
    ro.hidden1 = ro.hidden2 = 64;
    nets::ActionRemap remap(ro);
    const torch::Tensor z = torch::tensor({int64_t{0}, int64_t{4}});
    CHECK(remap->forward(s, z).sizes() == torch::IntArrayRef({batch, actions}));
  }
}

TEST_CASE("the U-Net generator equals deconvolving [x, encoder level] one latent at a time",
          "[conv]") {
  torch::manual_seed(3);
  const int64_t batch = 3, latents = 2, side = 16;  // 16 x 16: levels 8, 4 and the 2 x 2 embedding
  nets::LatentModel model(conv_model(side, latents));
  REQUIRE(model->options().skip_connections);  // the default for conv models
  const torch::Tensor s = torch::rand({batch, 3, side, side});
  torch::NoGradGuard no_grad;
  const nets::EncoderFeatures f = model->encoder->forward_features(s);
  REQUIRE(f.levels.size() == 2);
  CHECK(f.levels[0].sizes() == torch::IntArrayRef({batch, 30, 8, 8}));
  CHECK(f.levels[1].sizes() == torch::IntArrayRef({batch, 60, 4, 4}));
  CHECK(f.embedding.equal(model->encoder->forward(s)));
  const torch::Tensor deltas = model->predict_deltas(s);
  CHECK(deltas.equal(model->forward(s).deltas));
  CHECK_THROWS_AS(model->generator->forward(f.embedding), InputError);  // skips are required

  // As drawn: z's FC tiled and joined to E_p(s), then every deconvolution above the first reads
  // the concatenation [x, level of x's resolution] with one weight.
  auto p = model->generator->named_parameters();
  const auto deconv = [&](const torch::Tensor& x, int i, const torch::Tensor& skip) {
    const std::string name = "deconv" + std::to_string(i);
    torch::Tensor w = p[name + ".weight"], input = x;
    if (skip.defined()) {
      w = torch::cat({w, p["skip_" + name + ".weight"]}, 0);  // ConvTranspose: in x out x k x k
      input = torch::cat({x, skip}, 1);
    }
    return torch::conv_transpose2d(input, w, p[name + ".bias"], 2, 1);
  };
  for (int64_t z = 0; z < latents; ++z) {
    const torch::Tensor latent = torch::leaky_relu(
        p["fc_latent.weight"].select(1, z) + p["fc_latent.bias"], 0.2);  // FC of one-hot z
    torch::Tensor x = torch::cat({torch::leaky_relu(f.embedding.view({batch, 120, 2, 2}), 0.2),
                                  latent.view({1, 120, 1, 1}).expand({batch, 120, 2, 2})},
                                 1);
    x = torch::leaky_relu(deconv(x, 0, {}), 0.2);
    x = torch::leaky_relu(deconv(x, 1, f.levels[1]), 0.2);
    x = deconv(x, 2, f.levels[0]);
    CHECK((x - deltas.select(1, z)).abs().max().item<double>() < 1e-5);
  }

  // Off, it is the appendix's plain stack: no skip weights, and it needs no levels.
  nets::LatentModelOptions plain = conv_model(side, latents);
  plain.skip_connections = false;
  nets::LatentModel bottleneck(plain);
  for (const auto& q : bottleneck->named_parameters())
    CHECK(q.key().find("skip") == std::string::npos);
  CHECK(bottleneck->generator->forward(bottleneck->encoder->forward(s)).sizes() == deltas.sizes());
}

TEST_CASE("one conv step-1 step reaches every parameter and changes the losses", "[conv]") {
  torch::manual_seed(1);
  nets::LatentModel model(conv_model(64, 3));
  const torch::Tensor s = torch::rand({4, 3, 64, 64});
  const torch::Tensor delta = (torch::rand({4, 3, 64, 64}) - s) * 0.5;
  const methods::Step1Losses losses = methods::step1_losses(*model, s, delta);
  torch::autograd::backward({losses.l_min, losses.l_exp});
  for (const auto& p : model->named_parameters()) {
    INFO(p.key());
    REQUIRE(p.value().grad().defined());
    CHECK(p.value().grad().abs().sum().item<double>() > 0.0);
  }
  methods::Step1Options o;
  o.adam.lr = 1e-3;
  methods::Step1Trainer trainer(model, o);
  const double before = methods::evaluate_l_min(*model, s, delta);
  for (int i = 0; i < 5; ++i) trainer.step(s, delta);
  CHECK(methods::evaluate_l_min(*model, s, delta) < before);
}

TEST_CASE("embedding-space labelling picks the latent whose prediction produced s'", "[conv]") {
  torch::manual_seed(2);
  const int64_t batch = 6, latents = 4;
  nets::LatentModel model(conv_model(16, latents));
  model->eval();
  const torch::Tensor s = torch::rand({batch, 3, 16, 16});
  torch::Tensor deltas;
  {
    torch::NoGradGuard no_grad;
    deltas = model->forward(s).deltas;  // B x Z x 3 x 16 x 16
  }
  // Row b moves by latent (b * 3) % Z's own prediction, plus noise far smaller than the gaps
  // between the latents' predictions.
  const torch::Tensor truth = torch::arange(batch, torch::kInt64).mul(3).remainder(latents);
  const torch::Tensor chosen = deltas.index({torch::arange(batch, torch::kInt64), truth});
  const torch::Tensor next = s + chosen + 1e-6 * torch::randn_like(s);
  for (const auto distance : {methods::LabelDistance::Embedding, methods::LabelDistance::Auto,
                              methods::LabelDistance::State}) {
    const torch::Tensor labels = methods::closest_latents(*model, s, next, distance);
    CHECK(labels.equal(truth));
  }
  // A transition no latent explains still gets one of them.
  const torch::Tensor far =
      methods::closest_latents(*model, s, 1.0 - s, methods::LabelDistance::Embedding);
  CHECK(far.min().item<int64_t>() >= 0);
  CHECK(far.max().item<int64_t>() < latents);
}

// Timing, not a check: `test_core "[.bench][conv]"` prints µs per step-1 gradient step of the
// paper's image networks (|Z| = 5, batch 100) at 64 x 64 and 128 x 128, on 1 and 2 threads.
TEST_CASE("conv step-1 step time at 64 and 128, batch 100", "[.bench][conv]") {
  const int previous_threads = torch::get_num_threads();
  for (const int threads : {1, 2}) {
    torch::set_num_threads(threads);
    for (const int64_t side : {64, 128}) {
      torch::manual_seed(0);
      nets::LatentModel model(conv_model(side, 5));
      const torch::Tensor s = torch::rand({100, 3, side, side});
      const torch::Tensor delta = torch::rand({100, 3, side, side}) - s;
      methods::Step1Trainer trainer(model, {});
      trainer.step(s, delta);  // warm-up: allocations and first-touch
      const int steps = side == 64 ? 4 : 2;
      const auto start = std::chrono::steady_clock::now();
      for (int i = 0; i < steps; ++i) trainer.step(s, delta);
      const double us =
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
              .count() /
          steps;
      WARN("conv step 1, " << side << "x" << side << ", batch 100, |Z| 5, " << threads
                           << " thread(s): " << static_cast<int64_t>(us) << " us/step");
    }
  }
  torch::set_num_threads(previous_threads);
}

TEST_CASE("decode gives forward's deltas for chosen latents", "[conv]") {
  torch::manual_seed(4);
  for (const nets::NetKind kind : {nets::NetKind::Conv, nets::NetKind::Mlp}) {
    nets::LatentModelOptions o = conv_model(64, 4);
    if (kind == nets::NetKind::Mlp) o.kind = kind, o.observation_shape = {6};
    nets::LatentModel model(o);
    const torch::Tensor s =
        kind == nets::NetKind::Conv ? torch::rand({3, 3, 64, 64}) : torch::randn({3, 6});
    const nets::EncoderFeatures f = model->encoder->forward_features(s);
    const torch::Tensor all = model->generator->forward(f.embedding, f.levels);
    const torch::Tensor chosen = torch::tensor({3, 0, 2, 2, 1, 1}, torch::kInt64).view({3, 2});
    const torch::Tensor some = model->generator->decode(f.embedding, chosen, f.levels);
    REQUIRE(some.size(1) == 2);
    for (int64_t b = 0; b < 3; ++b)
      for (int64_t k = 0; k < 2; ++k)
        CHECK((some[b][k] - all[b][chosen[b][k].item<int64_t>()]).abs().max().item<double>() <
              1e-5);
    CHECK_THROWS_AS(model->generator->decode(f.embedding, chosen.narrow(0, 0, 2), f.levels),
                    std::invalid_argument);
  }
}

TEST_CASE("step 1's winners-only pass has the losses and gradients of the full one", "[conv]") {
  torch::manual_seed(5);
  nets::LatentModel model(conv_model(64, 3));
  // In double precision: π's gradient is a difference of dot products over 12,288 pixels that
  // nearly cancel at initialisation, so in float32 the two passes' summation orders alone move
  // it by up to 12% (measured on an AVX-512 machine). Double checks the algebra, not rounding.
  model->to(torch::kFloat64);
  const torch::Tensor s = torch::rand({4, 3, 64, 64}, torch::kFloat64);
  const torch::Tensor delta = (torch::rand({4, 3, 64, 64}, torch::kFloat64) - s) * 0.5;
  const methods::Step1Losses full = methods::step1_losses(*model, s, delta);
  const methods::Step1Losses winners = methods::step1_losses_winners_only(*model, s, delta);
  CHECK(winners.l_min.item<double>() == Approx(full.l_min.item<double>()).epsilon(1e-12));
  CHECK(winners.l_exp.item<double>() == Approx(full.l_exp.item<double>()).epsilon(1e-12));
  const auto full_grads = test::gradients_by_name(model, full.l_min + full.l_exp);
  const auto winner_grads = test::gradients_by_name(model, winners.l_min + winners.l_exp);
  for (const auto& [name, g] : full_grads) {
    INFO(name);
    CHECK((winner_grads.at(name) - g).abs().max().item<double>() <=
          1e-12 + 1e-9 * g.abs().max().item<double>());
  }
}

TEST_CASE("G's split first deconvolution is the concatenated one", "[conv]") {
  // The same weights with split_first_layer on and off: outputs and every gradient, in double
  // precision (the summation orders differ), for all latents and for chosen ones.
  torch::manual_seed(11);
  nets::LatentModelOptions split = conv_model(32, 3), joined = conv_model(32, 3);
  joined.split_first_layer = false;
  nets::LatentModel a(split), b(joined);
  a->to(torch::kFloat64);
  b->to(torch::kFloat64);
  {
    torch::NoGradGuard no_grad;
    const auto from = a->named_parameters();
    for (auto& p : b->named_parameters()) p.value().copy_(from[p.key()]);
  }
  const torch::Tensor s = torch::rand({5, 3, 32, 32}, torch::kFloat64);
  const torch::Tensor chosen = torch::tensor({2, 0, 1, 1, 2}, torch::kInt64).unsqueeze(1);
  for (const bool all_latents : {true, false}) {
    INFO("all latents " << all_latents);
    const auto output = [&](nets::LatentModel& m) {
      const nets::EncoderFeatures f = m->encoder->forward_features(s);
      return all_latents ? m->generator->forward(f.embedding, f.levels)
                         : m->generator->decode(f.embedding, chosen, f.levels);
    };
    const torch::Tensor ya = output(a), yb = output(b);
    CHECK((ya - yb).abs().max().item<double>() <= 1e-12 * yb.abs().max().item<double>());
    const torch::Tensor weights = torch::rand_like(ya);
    const auto ga = test::gradients_by_name(a, (ya * weights).sum());
    const auto gb = test::gradients_by_name(b, (yb * weights).sum());
    for (const auto& [name, g] : gb) {
      INFO(name);
      CHECK((ga.at(name) - g).abs().max().item<double>() <=
            1e-12 + 1e-9 * g.abs().max().item<double>());
    }
  }
}

// LAPO through the Method interface: option checks, the vector quantiser's straight-through
// gradient and losses on a hand-made example, stage 1 on CartPole demonstrations, a short online
// phase, and the checkpoint.
#include <filesystem>
#include <fstream>

#include <torch/torch.h>
#include <catch2/catch.hpp>

#include "base/input_error.h"
#include "core_test_utils.h"
#include "envs/registry.h"
#include "envs/vector_env.h"
#include "ilpo/methods/lapo/lapo_method.h"
#include "ilpo/methods/lapo/vector_quantizer.h"
#include "ilpo/methods/saved_policy.h"

using namespace ilpo;
using Catch::Matchers::Contains;

namespace {

const data::TransitionSplit& lapo_split() {
  static const data::TransitionSplit split{test::cartpole_demos(3000, 0.25, 1),
                                           test::cartpole_demos(500, 0.25, 2)};
  return split;
}

methods::LapoOptions quick_lapo_options() {
  methods::LapoOptions o;
  o.stage1_epochs = 2;
  o.policy_epochs = 2;
  o.seed = 3;
  return o;
}

/// Drives `method` as the runner does for `steps` interactions on a CartPole of its own.
void lapo_interact(methods::Method& method, int64_t steps, uint64_t env_seed) {
  auto env = envs::make_env("CartPole-v1");
  envs::Observation obs = env->reset(env_seed);
  envs::StepResult result;
  for (int64_t t = 0; t < steps; ++t) {
    const int a = method.act_online(*env, obs);
    env->step(a, result);
    method.observe_online({obs, a, result});
    if (result.terminated || result.truncated)
      env->reset(std::nullopt, obs);
    else
      obs = result.observation;
  }
}

}  // namespace

TEST_CASE("LAPO's option checks name the field", "[lapo]") {
  auto with = [](auto change) {
    methods::LapoOptions o;
    change(o);
    return o;
  };
  CHECK_NOTHROW(methods::validate(methods::LapoOptions{}));
  CHECK_THROWS_WITH(methods::validate(with([](auto& o) { o.latent_dim = 0; })),
                    Contains("latent_dim"));
  CHECK_THROWS_WITH(methods::validate(with([](auto& o) { o.latent_dim = 15; })),
                    Contains("multiple of num_codebooks"));
  CHECK_THROWS_WITH(methods::validate(with([](auto& o) { o.codebook_size = 0; })),
                    Contains("codebook_size"));
  CHECK_THROWS_WITH(methods::validate(with([](auto& o) { o.commitment_cost = -1; })),
                    Contains("commitment_cost"));
  CHECK_THROWS_WITH(methods::validate(with([](auto& o) { o.ema_decay = 1.0; })),
                    Contains("ema_decay"));
  CHECK_THROWS_WITH(methods::validate(with([](auto& o) { o.epsilon = 1.5; })), Contains("epsilon"));
  CHECK_THROWS_WITH(methods::validate(with([](auto& o) { o.decoder_batch_size = 0; })),
                    Contains("decoder_batch_size"));
  CHECK_THROWS_WITH(methods::validate(with([](auto& o) { o.policy_adam.lr = 0; })),
                    Contains("latent policy") && Contains("lr"));
  CHECK_THROWS_WITH(methods::validate(with([](auto& o) { o.net_kind = nets::NetKind::Conv; })),
                    Contains("net_kind"));
  CHECK_THROWS_AS(
      methods::LapoMethod(methods::LapoOptions{}, test::cartpole_spec(), data::TransitionSplit{}),
      InputError);
}

TEST_CASE("LAPO's quantiser: nearest codes, straight-through gradient, VQ losses", "[lapo]") {
  methods::VectorQuantizerOptions q;
  q.dim = 2;
  q.num_codebooks = 1;
  q.codebook_size = 2;
  q.commitment_cost = 0.25;
  q.ema = false;
  methods::VectorQuantizer vq(q);
  vq->set_codebook(torch::tensor({0.0f, 0.0f, 1.0f, 1.0f}).reshape({1, 2, 2}));

  // A linear "encoder" in front, so the test sees the gradient reach its weight.
  torch::nn::Linear encoder(torch::nn::LinearOptions(2, 2).bias(false));
  {
    torch::NoGradGuard no_grad;
    encoder->weight.copy_(torch::eye(2));
  }
  const torch::Tensor x = torch::tensor({0.2f, 0.1f, 0.9f, 1.3f}).reshape({2, 2});
  const torch::Tensor z_e = encoder(x);
  const methods::QuantizerOutput out = vq(z_e);
  CHECK(out.indices.flatten().to(torch::kInt64).equal(torch::tensor({0, 1}, torch::kInt64)));
  CHECK(torch::allclose(out.quantized, torch::tensor({0.0f, 0.0f, 1.0f, 1.0f}).reshape({2, 2})));
  // mean((z_e - e)²) over the 4 elements: (0.04 + 0.01 + 0.01 + 0.09) / 4 = 0.0375.
  CHECK(out.codebook_loss.item<double>() == Approx(0.0375));
  CHECK(out.commitment_loss.item<double>() == Approx(0.25 * 0.0375));

  // Straight-through: d(Σ w ⊙ z_q)/dz_e = w, so the encoder weight's gradient is wᵀx.
  const torch::Tensor w = torch::tensor({1.0f, -2.0f, 3.0f, 0.5f}).reshape({2, 2});
  (out.quantized * w).sum().backward();
  CHECK(torch::allclose(encoder->weight.grad(), w.t().matmul(x)));
  const torch::Tensor codebook_grad = vq->codebook().grad();  // z_q's value path is detached
  CHECK((!codebook_grad.defined() || codebook_grad.abs().sum().item<double>() == 0.0));

  // The codebook loss moves the chosen entries towards the encoder outputs: 2 (e - z_e) / 4.
  encoder->zero_grad();
  const methods::QuantizerOutput again = vq(encoder(x));
  again.codebook_loss.backward();
  CHECK(torch::allclose(vq->codebook().grad(),
                        torch::tensor({-0.1f, -0.05f, 0.05f, -0.15f}).reshape({1, 2, 2})));
  const torch::Tensor encoder_grad = encoder->weight.grad();  // sg(z_e): nothing reaches it
  CHECK((!encoder_grad.defined() || encoder_grad.abs().sum().item<double>() == 0.0));

  // Product quantisation: each half picks from its own codebook.
  q.dim = 4;
  q.num_codebooks = 2;
  methods::VectorQuantizer pq(q);
  pq->set_codebook(torch::tensor({0.f, 0.f, 1.f, 1.f, 5.f, 5.f, -5.f, -5.f}).reshape({2, 2, 2}));
  const methods::QuantizerOutput p = pq(torch::tensor({0.9f, 0.8f, -4.0f, -6.0f}).reshape({1, 4}));
  CHECK(p.indices.flatten().equal(torch::tensor({1, 1}, torch::kInt64)));
  CHECK(torch::allclose(p.quantized, torch::tensor({1.f, 1.f, -5.f, -5.f}).reshape({1, 4})));

  // EMA: with decay 0.5 and no smoothing, an entry assigned x moves to 0.5 e + 0.5 x (its count
  // starts at 1); the unassigned entry stays.
  q.dim = 2;
  q.num_codebooks = 1;
  q.ema = true;
  q.ema_decay = 0.5;
  q.ema_epsilon = 0.0;
  methods::VectorQuantizer ema(q);
  ema->set_codebook(torch::tensor({0.0f, 0.0f, 4.0f, 4.0f}).reshape({1, 2, 2}));
  ema->train();
  const methods::QuantizerOutput e = ema(torch::tensor({1.0f, -1.0f}).reshape({1, 2}));
  CHECK(e.codebook_loss.item<double>() == 0.0);
  CHECK(torch::allclose(ema->codebook(),
                        torch::tensor({0.5f, -0.5f, 4.0f, 4.0f}).reshape({1, 2, 2})));
  ema->eval();
  ema(torch::tensor({1.0f, -1.0f}).reshape({1, 2}));  // no update in evaluation mode
  CHECK(torch::allclose(ema->codebook(),
                        torch::tensor({0.5f, -0.5f, 4.0f, 4.0f}).reshape({1, 2, 2})));

  const methods::CodeUsage usage = methods::code_usage(
      torch::tensor({0, 1, 0, 1, 1, 1, 1, 1}, torch::kInt64).reshape({4, 2}), 2);
  CHECK(usage.distinct == 2);
  CHECK(usage.perplexity == Approx((2.0 + 1.0) / 2.0));
}

TEST_CASE("LAPO's stage 1 lowers the next-state loss on CartPole demonstrations", "[lapo]") {
  methods::LapoOptions o = quick_lapo_options();
  o.stage1_epochs = 8;
  methods::LapoMethod lapo(o, test::cartpole_spec(), lapo_split());
  const auto& val = lapo_split().validation;
  const double before = lapo.next_state_loss(val.states, val.next_states);
  lapo.train_offline();
  const double after = lapo.next_state_loss(val.states, val.next_states);
  CHECK(after < 0.2 * before);
  CHECK(lapo.offline_summary().val_next_state_loss == Approx(after));
  REQUIRE(lapo.stage1_history().size() == 8);
  CHECK(lapo.stage1_history().back() < lapo.stage1_history().front());
  // The latent carries what the state alone does not: without it (z = 0) the error is larger.
  torch::NoGradGuard no_grad;
  const torch::Tensor s = val.states.to(torch::kFloat32), s2 = val.next_states.to(torch::kFloat32);
  const torch::Tensor blind =
      torch::mse_loss(lapo.forward_model()->forward(s, torch::zeros({s.size(0), o.latent_dim})),
                      lapo.forward_model()->target(s, s2));
  CHECK(after < blind.item<double>());
  CHECK(lapo.offline_summary().distinct_codes >= 2);
}

TEST_CASE("LAPO runs a short online phase and saves lapo.pt", "[lapo]") {
  methods::LapoMethod lapo(quick_lapo_options(), test::cartpole_spec(), lapo_split());
  CHECK(lapo.name() == "lapo");
  CHECK(lapo.learns_online());
  test::TempDir dir;
  lapo.save_checkpoint(dir.path().string());  // nothing before train_offline
  CHECK_FALSE(std::filesystem::exists(dir.path() / methods::LapoMethod::kCheckpointFile));

  lapo.train_offline();
  lapo_interact(lapo, 100, 5);
  const int64_t batch = quick_lapo_options().decoder_batch_size;
  CHECK(lapo.buffer_size() == 100);
  CHECK(lapo.decoder_updates() == 100 - batch + 1);
  const auto m = lapo.metrics();
  CHECK(std::isfinite(test::metric(m, "lapo_decoder_loss")));
  CHECK(std::isfinite(test::metric(m, "lapo_policy_loss")));
  const double accuracy = test::metric(m, "lapo_decoder_demo_accuracy");
  CHECK((accuracy >= 0.0 && accuracy <= 1.0));
  CHECK(test::metric(m, "lapo_explore_fraction") == Approx(0.2).margin(0.12));

  // act_greedy over a batch is argmax decoder(π(s), s), in one pass.
  envs::VectorEnv vec([] { return envs::make_env("CartPole-v1"); }, envs::VectorEnvOptions{6, 1});
  vec.reset(17);
  std::vector<int> actions;
  lapo.act_greedy(vec, actions);
  REQUIRE(actions.size() == 6);
  {
    torch::NoGradGuard no_grad;
    const torch::Tensor obs =
        torch::from_blob(const_cast<float*>(vec.observations().values.data()), {6, 4}).clone();
    const torch::Tensor expected =
        lapo.decoder()->forward(lapo.latent_policy()->forward(obs), obs).argmax(1);
    for (int i = 0; i < 6; ++i)
      CHECK(actions[static_cast<size_t>(i)] == expected[i].item<int64_t>());
  }

  lapo.save_checkpoint(dir.path().string());
  const auto file = dir.path() / methods::LapoMethod::kCheckpointFile;
  REQUIRE(std::filesystem::is_regular_file(file));
  std::ifstream in(file, std::ios::binary);
  char magic[2] = {0, 0};
  in.read(magic, 2);
  CHECK((magic[0] == 'P' && magic[1] == 'K'));  // a zip archive, as torch::save writes
  torch::serialize::InputArchive archive, decoder_part;
  archive.load_from(file.string());
  archive.read("decoder", decoder_part);
  for (const char* part : {"inverse_model", "forward_model", "latent_policy"}) {
    torch::serialize::InputArchive sub;
    CHECK_NOTHROW(archive.read(part, sub));
  }
  // The file alone rebuilds the acting networks: the saved policy acts as the method does.
  const auto saved = methods::load_policy(file.string());
  CHECK(saved->method() == "lapo");
  std::vector<int> from_file;
  saved->act_greedy(vec, from_file);
  CHECK(from_file == actions);
}

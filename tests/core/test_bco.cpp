// BCO(α) through the Method interface: architecture, the inverse model on CartPole's real
// dynamics, label independence from the demonstrations' actions, iteration accounting, seeding
// and checkpoints.
#include <filesystem>

#include <torch/torch.h>
#include <catch2/catch.hpp>

#include "core_test_utils.h"
#include "base/input_error.h"
#include "envs/registry.h"
#include "ilpo/methods/bco/bco_method.h"

using namespace ilpo;

namespace {

const data::TransitionSplit& bco_split() {
  static const data::TransitionSplit split{test::cartpole_demos(1000, 0.25, 1),
                                           test::cartpole_demos(300, 0.25, 2)};
  return split;
}

methods::BcoOptions quick_bco_options() {
  methods::BcoOptions o;
  o.pre_interactions = 30;
  o.steps_per_iteration = 20;
  o.inverse_updates = 20;
  o.policy_updates = 20;
  o.seed = 4;
  return o;
}

/// Drives `method` the way the runner does, for `steps` interactions on a CartPole of its own;
/// returns the actions it took. `after_each(t)` runs after interaction t (1-based).
template <typename AfterEach>
std::vector<int> interact(methods::Method& method, int64_t steps, uint64_t env_seed,
                          AfterEach after_each) {
  auto env = envs::make_env("CartPole-v1");
  envs::Observation obs = env->reset(env_seed);
  envs::StepResult result;
  std::vector<int> actions;
  for (int64_t t = 1; t <= steps; ++t) {
    const int a = method.act_online(*env, obs);
    actions.push_back(a);
    env->step(a, result);
    method.observe_online({obs, a, result});
    if (result.terminated || result.truncated)
      env->reset(std::nullopt, obs);
    else
      obs = result.observation;
    after_each(t);
  }
  return actions;
}

std::vector<int> interact(methods::Method& method, int64_t steps, uint64_t env_seed) {
  return interact(method, steps, env_seed, [](int64_t) {});
}

}  // namespace

TEST_CASE("BCO's networks have the paper's shapes and bad options are refused", "[bco]") {
  methods::BcoNetworkOptions n;
  n.observation_shape = {6};
  n.num_actions = 3;
  methods::InverseDynamics f(n);
  methods::BcoPolicy pi(n);
  const torch::Tensor s = torch::randn({5, 6}), s2 = torch::randn({5, 6});
  CHECK(f->forward(s, s2).sizes() == std::vector<int64_t>{5, 3});
  CHECK(pi->forward(s).sizes() == std::vector<int64_t>{5, 3});
  const int64_t encoder = (6 * 128 + 128) + (128 * 256 + 256);
  CHECK(test::parameter_count(*f) == encoder + (2 * 256 * 3 + 3));  // one E_p for s and s'
  CHECK(test::parameter_count(*pi) == encoder + (256 * 64 + 64) + (64 * 32 + 32) + (32 * 3 + 3));
  // f reads the pair in order: swapping s and s' changes the logits.
  torch::NoGradGuard no_grad;
  CHECK_FALSE(torch::allclose(f->forward(s, s2), f->forward(s2, s)));

  const auto spec = test::cartpole_spec();
  auto with = [](auto change) {
    methods::BcoOptions o;
    change(o);
    return o;
  };
  CHECK_THROWS_AS(
      methods::BcoMethod(with([](auto& o) { o.steps_per_iteration = 0; }), spec, bco_split()),
      InputError);
  CHECK_THROWS_AS(
      methods::BcoMethod(with([](auto& o) { o.pre_interactions = 0; }), spec, bco_split()),
      InputError);
  CHECK_THROWS_AS(methods::BcoMethod(with([](auto& o) { o.epsilon = -0.1; }), spec, bco_split()),
                  InputError);
  CHECK_THROWS_AS(methods::BcoMethod(methods::BcoOptions{}, spec, data::TransitionSplit{}),
                  InputError);
}

TEST_CASE("BCO's inverse model learns CartPole's dynamics from random interactions", "[bco]") {
  methods::BcoOptions o = quick_bco_options();
  o.pre_interactions = 400;
  o.inverse_updates = 600;
  methods::BcoMethod bco(o, test::cartpole_spec(), bco_split());
  interact(bco, 400, 21);
  REQUIRE(bco.iterations() == 1);
  const auto m = bco.metrics();
  CHECK(test::metric(m, "bco_explore_fraction") == 1.0);  // phase 0 acts at random
  CHECK(test::metric(m, "bco_inverse_accuracy") > 0.85);
  // On the demonstrations' own states (a different distribution), f names the action the
  // demonstrator really took far more often than chance (0.5).
  CHECK(test::metric(m, "bco_label_agreement") > 0.8);
  CHECK(test::metric(m, "bco_val_label_agreement") > 0.8);
}

TEST_CASE("BCO retrains exactly every steps_per_iteration interactions after phase 0", "[bco]") {
  methods::BcoMethod bco(quick_bco_options(), test::cartpole_spec(), bco_split());
  CHECK(bco.learns_online());
  int64_t retrainings_seen = 0;
  interact(bco, 110, 3, [&](int64_t t) {
    // Iterations complete at 30, 50, 70, 90, 110.
    const int64_t expected = t < 30 ? 0 : 1 + (t - 30) / 20;
    if (bco.iterations() != expected) FAIL("after " << t << " interactions: " << bco.iterations());
    retrainings_seen = bco.iterations();
  });
  CHECK(retrainings_seen == 5);
  const auto m = bco.metrics();
  CHECK(test::metric(m, "bco_interactions") == 110);
  CHECK(test::metric(m, "bco_iterations") == 5);
  // 30 random phase-0 actions, then 80 epsilon-greedy ones (epsilon 0.2).
  CHECK(test::metric(m, "bco_explore_fraction") > 30.0 / 110);
  CHECK(test::metric(m, "bco_explore_fraction") < 0.7);
  CHECK(std::isfinite(test::metric(m, "bco_inverse_heldout_accuracy")));
  CHECK(std::isfinite(test::metric(m, "bco_policy_loss")));
  CHECK(bco.demonstration_labels().size(0) == bco_split().train.size());
}

TEST_CASE("BCO's labels and policy never depend on the demonstrations' actions", "[bco]") {
  data::TransitionSplit scrambled = bco_split();
  // Every action replaced: inverted, so a label read from them would differ everywhere.
  scrambled.train.actions = 1 - scrambled.train.actions;
  scrambled.validation.actions = 1 - scrambled.validation.actions;
  methods::BcoMethod real(quick_bco_options(), test::cartpole_spec(), bco_split());
  methods::BcoMethod fake(quick_bco_options(), test::cartpole_spec(), scrambled);
  const auto real_actions = interact(real, 70, 5);
  const auto fake_actions = interact(fake, 70, 5);
  CHECK(real_actions == fake_actions);
  CHECK(torch::equal(real.demonstration_labels(), fake.demonstration_labels()));
  torch::NoGradGuard no_grad;
  const torch::Tensor s = bco_split().validation.states;
  CHECK(torch::equal(real.policy()->forward(s), fake.policy()->forward(s)));
  // The diagnostic does read them: agreement with inverted actions is the complement.
  CHECK(test::metric(real.metrics(), "bco_label_agreement") ==
        Approx(1.0 - test::metric(fake.metrics(), "bco_label_agreement")));
}

TEST_CASE("BCO repeats exactly for a seed, differs across seeds, and saves bco.pt", "[bco]") {
  auto run = [](uint64_t seed, std::vector<int>& actions) {
    methods::BcoOptions o = quick_bco_options();
    o.seed = seed;
    auto bco = std::make_unique<methods::BcoMethod>(o, test::cartpole_spec(), bco_split());
    actions = interact(*bco, 60, 9);
    return bco;
  };
  std::vector<int> actions_a, actions_b, actions_c;
  const auto a = run(12, actions_a), b = run(12, actions_b), c = run(13, actions_c);
  CHECK(actions_a == actions_b);
  CHECK(actions_a != actions_c);
  CHECK(torch::equal(a->demonstration_labels(), b->demonstration_labels()));
  {
    torch::NoGradGuard no_grad;
    const torch::Tensor s = bco_split().validation.states;
    CHECK(torch::equal(a->policy()->forward(s), b->policy()->forward(s)));
    CHECK_FALSE(torch::equal(a->policy()->forward(s), c->policy()->forward(s)));
  }
  // act_greedy over a batch is the policy, one forward pass.
  envs::VectorEnv vec([] { return envs::make_env("CartPole-v1"); }, envs::VectorEnvOptions{6, 1});
  vec.reset(17);
  std::vector<int> batch;
  a->act_greedy(vec, batch);
  REQUIRE(batch.size() == 6);
  {
    torch::NoGradGuard no_grad;
    const torch::Tensor obs =
        torch::from_blob(const_cast<float*>(vec.observations().values.data()), {6, 4}).clone();
    const torch::Tensor expected = a->policy()->forward(obs).argmax(1);
    for (int i = 0; i < 6; ++i) CHECK(batch[static_cast<size_t>(i)] == expected[i].item<int64_t>());
  }

  const auto dir =
      std::filesystem::temp_directory_path() / ("ilpo_bco_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  methods::BcoMethod fresh(quick_bco_options(), test::cartpole_spec(), bco_split());
  fresh.save_checkpoint(dir.string());
  CHECK_FALSE(std::filesystem::exists(dir / methods::BcoMethod::kCheckpointFile));
  a->save_checkpoint(dir.string());
  const auto file = dir / methods::BcoMethod::kCheckpointFile;
  REQUIRE(std::filesystem::is_regular_file(file));
  torch::serialize::InputArchive archive, policy_part, inverse_part;
  archive.load_from(file.string());
  archive.read("policy", policy_part);
  archive.read("inverse_dynamics", inverse_part);
  methods::BcoPolicy loaded(a->policy()->options());
  loaded->load(policy_part);
  torch::NoGradGuard no_grad;
  const torch::Tensor s = bco_split().validation.states;
  CHECK(torch::equal(loaded->forward(s), a->policy()->forward(s)));
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
}

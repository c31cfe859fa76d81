// Behavioural cloning through the Method interface: architecture, learning, seeding, checkpoints.
#include <filesystem>

#include <torch/torch.h>
#include <catch2/catch.hpp>

#include "core_test_utils.h"
#include "base/input_error.h"
#include "envs/registry.h"
#include "ilpo/methods/bc/bc_method.h"

using namespace ilpo;

namespace {

// Clean expert demonstrations: the expert is a deterministic function of the state, so a good
// clone agrees with it on held-out episodes almost everywhere.
const data::TransitionSplit& clean_split() {
  static const data::TransitionSplit split{test::cartpole_demos(2000, 0.0, 1),
                                           test::cartpole_demos(500, 0.0, 2)};
  return split;
}

methods::BcOptions quick_bc_options() {
  methods::BcOptions o;
  o.epochs = 3;
  o.seed = 5;
  return o;
}

}  // namespace

TEST_CASE("BC's policy is E_p -> lrelu -> FC|A| and bad options are refused", "[bc]") {
  methods::BcPolicyOptions p;
  p.observation_shape = {6};
  p.num_actions = 3;
  methods::BcPolicy policy(p);
  CHECK(policy->forward(torch::randn({7, 6})).sizes() == std::vector<int64_t>{7, 3});
  // E_p: 6 -> 128 -> 256; head: 256 -> 3 (the standardiser holds buffers, not parameters).
  CHECK(test::parameter_count(*policy) == (6 * 128 + 128) + (128 * 256 + 256) + (256 * 3 + 3));

  const auto spec = test::cartpole_spec();
  auto with = [](auto change) {
    methods::BcOptions o;
    change(o);
    return o;
  };
  CHECK_THROWS_AS(methods::BcMethod(with([](auto& o) { o.batch_size = 0; }), spec, clean_split()),
                  InputError);
  CHECK_THROWS_AS(methods::BcMethod(with([](auto& o) { o.adam.lr = 0; }), spec, clean_split()),
                  InputError);
  CHECK_THROWS_AS(methods::BcMethod(with([](auto& o) { o.device = "tpu"; }), spec, clean_split()),
                  InputError);
  data::TransitionSplit no_actions = clean_split();
  no_actions.train.actions = torch::Tensor();
  CHECK_THROWS_AS(methods::BcMethod(methods::BcOptions{}, spec, no_actions), InputError);
}

TEST_CASE("BC learns CartPole's demonstrated actions, measured on held-out episodes", "[bc]") {
  methods::BcOptions o = quick_bc_options();
  o.epochs = 8;
  methods::BcMethod bc(o, test::cartpole_spec(), clean_split());
  CHECK_FALSE(bc.learns_online());
  bc.train_offline();
  const auto m = bc.metrics();
  CHECK(test::metric(m, "bc_epochs") == 8);
  REQUIRE(bc.epoch_losses().size() == 8);
  CHECK(bc.epoch_losses().back() < bc.epoch_losses().front());
  CHECK(test::metric(m, "bc_train_accuracy") > 0.85);
  CHECK(test::metric(m, "bc_val_accuracy") > 0.85);  // chance is about 0.5
  CHECK_THROWS_AS(bc.train_offline(), std::logic_error);

  // act_greedy over a batch is the same policy as one observation at a time.
  auto env = envs::make_env("CartPole-v1");
  envs::VectorEnv vec([] { return envs::make_env("CartPole-v1"); }, envs::VectorEnvOptions{8, 1});
  vec.reset(11);
  std::vector<int> batch;
  bc.act_greedy(vec, batch);
  REQUIRE(batch.size() == 8);
  for (int i = 0; i < 8; ++i) {
    envs::Observation one;
    one.values.assign(vec.observations().values.begin() + 4 * i,
                      vec.observations().values.begin() + 4 * (i + 1));
    CHECK(bc.act_online(*env, one) == batch[static_cast<size_t>(i)]);
  }
}

TEST_CASE("BC repeats exactly for a seed, differs across seeds, and saves bc.pt", "[bc]") {
  auto train = [](uint64_t seed) {
    methods::BcOptions o = quick_bc_options();
    o.epochs = 1;
    o.seed = seed;
    auto bc = std::make_unique<methods::BcMethod>(o, test::cartpole_spec(), clean_split());
    bc->train_offline();
    return bc;
  };
  const auto a = train(8), b = train(8), c = train(9);
  const torch::Tensor s = clean_split().validation.states;
  torch::NoGradGuard no_grad;
  CHECK(torch::equal(a->policy()->forward(s), b->policy()->forward(s)));
  CHECK_FALSE(torch::equal(a->policy()->forward(s), c->policy()->forward(s)));
  CHECK(a->epoch_losses() == b->epoch_losses());

  const auto dir =
      std::filesystem::temp_directory_path() / ("ilpo_bc_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  methods::BcMethod untrained(quick_bc_options(), test::cartpole_spec(), clean_split());
  untrained.save_checkpoint(dir.string());
  CHECK_FALSE(std::filesystem::exists(dir / methods::BcMethod::kCheckpointFile));
  a->save_checkpoint(dir.string());
  REQUIRE(std::filesystem::is_regular_file(dir / methods::BcMethod::kCheckpointFile));
  // The archive loads back into a fresh policy that acts identically.
  methods::BcPolicy loaded(a->policy()->options());
  torch::serialize::InputArchive archive, part;
  archive.load_from((dir / methods::BcMethod::kCheckpointFile).string());
  archive.read("policy", part);
  loaded->load(part);
  CHECK(torch::equal(loaded->forward(s), a->policy()->forward(s)));
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
}

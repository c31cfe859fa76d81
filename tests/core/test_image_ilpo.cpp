// ILPO on CoinRun images: demonstrations collected here with the planner expert, step 1 streamed
// from the dataset file through the conv/deconv networks, then step 2 acting on pixels.
#include <unistd.h>

#include <filesystem>

#include <torch/torch.h>
#include <catch2/catch.hpp>

#include "base/input_error.h"
#include "core_test_utils.h"
#include "envs/registry.h"
#include "envs/vector_env.h"
#include "ilpo/data/collect.h"
#include "ilpo/data/demo_dataset.h"
#include "ilpo/data/image_batch_stream.h"
#include "ilpo/data/transitions.h"
#include "ilpo/methods/bc/bc_method.h"
#include "ilpo/methods/bco/bco_method.h"
#include "ilpo/methods/ilpo/checkpoint_policy.h"
#include "ilpo/methods/ilpo/ilpo_method.h"
#include "ilpo/methods/ilpo/step1_trainer.h"
#include "ilpo/methods/saved_policy.h"

using namespace ilpo;
namespace fs = std::filesystem;

namespace {

const envs::EnvParams kCoinRun64{{"resolution", "64"}, {"num_levels", "1"}};

/// About `steps` planner transitions (30% random actions) on one easy 64 x 64 CoinRun level.
std::string collect_coinrun(const test::TempDir& dir, int64_t steps, uint64_t seed) {
  data::CollectOptions o;
  o.steps = steps;
  o.noise = 0.3;
  o.seed = seed;
  o.clean_eval_episodes = 0;
  const std::string out = dir / "coinrun";
  data::collect_demonstrations("CoinRun", kCoinRun64, "planner", o, out, false);
  return out;
}

nets::LatentModelOptions coinrun_model(int64_t latents) {
  nets::LatentModelOptions o;
  o.kind = nets::NetKind::Conv;
  o.observation_shape = {3, 64, 64};
  o.latents = latents;
  o.latent_embedding = 120;
  return o;
}

}  // namespace

TEST_CASE("streamed step 1 on CoinRun frames learns: L_min falls below the mean-delta baseline",
          "[image][.slow]") {
  test::TempDir dir;
  const std::string path = collect_coinrun(dir, 400, 3);
  const data::Transitions all = data::to_transitions(data::DemoDataset::load(path));
  const torch::Tensor deltas = all.next_states - all.states;
  // Predicting the mean Δ for every row: what a model that ignores s and z achieves.
  const double mean_delta_baseline =
      (deltas - deltas.mean(0, true)).square().flatten(1).sum(1).mean().item<double>();

  for (const uint64_t seed : {0, 1}) {
    torch::manual_seed(seed);
    nets::LatentModel model(coinrun_model(4));
    const double initial = methods::evaluate_l_min(*model, all.states, deltas, 64);
    methods::Step1Options o;
    o.epochs = 30;  // ~370 steps: 6 epochs (75 steps) only reached the mean-delta baseline
    o.batch_size = 32;
    // The paper's optimiser (Step1Options' default, lr 2e-4). Without the U-Net skips
    // (LatentModelOptions::skip_connections) seed 1 stayed on the mean-delta plateau (161.6 vs
    // 161.2) and seed 0 ended at 141; with them seed 0 ends at 87.
    o.seed = seed;
    methods::Step1Trainer trainer(model, o);
    data::ImageBatchStreamOptions so;
    so.dataset_dir = path;
    so.batch_size = o.batch_size;
    so.epochs = o.epochs;
    so.seed = seed;
    data::ImageBatchStream stream(so);
    trainer.fit(stream, {});
    const double final_l_min = methods::evaluate_l_min(*model, all.states, deltas, 64);
    INFO("seed " << seed << ": initial " << initial << ", final " << final_l_min
                 << ", mean-delta baseline " << mean_delta_baseline);
    CHECK(final_l_min < 0.5 * initial);
    CHECK(final_l_min < mean_delta_baseline);
  }
}

TEST_CASE("ILPO with conv networks streams step 1 and acts on CoinRun pixels", "[image]") {
  test::TempDir dir;
  const std::string path = collect_coinrun(dir, 120, 4);
  const data::DemoDataset dataset = data::DemoDataset::load(path);
  const data::TransitionSplit demos = data::split_by_episode(dataset, {0.0, 0});
  auto env = envs::make_env("CoinRun", kCoinRun64);

  methods::IlpoOptions o;
  o.net_kind = nets::NetKind::Conv;
  o.latent_actions = 3;
  o.step1_epochs = 1;
  o.step1_batch_size = 16;
  o.step2_batch_size = 4;
  methods::IlpoMethod ilpo(o, env->spec(), {{}, demos.train});  // validation: a small subset
  CHECK(ilpo.options().label_distance == methods::LabelDistance::Embedding);  // auto, for images
  ilpo.stream_step1_from(path, {});
  ilpo.train_offline();
  CHECK(ilpo.step1_summary().steps == dataset.metadata().total_steps / 16);
  CHECK(std::isfinite(ilpo.step1_summary().l_min));

  envs::Observation obs = env->reset(7);
  envs::StepResult result;
  for (int t = 0; t < 6; ++t) {
    const int a = ilpo.act_online(*env, obs);
    REQUIRE(a >= 0);
    REQUIRE(a < env->spec().num_actions);
    env->step(a, result);
    ilpo.observe_online({obs, a, result});
    obs = result.terminated || result.truncated ? env->reset(8 + t) : result.observation;
  }
  CHECK(ilpo.remap_learner()->size() == 6);
  CHECK(ilpo.remap_learner()->updates() >= 1);

  // The saved policy acts on pixels as the method does (what `ilpo eval` plays).
  ilpo.save_checkpoint(dir.path().string());
  const auto loaded = methods::load_policy(dir.path().string());
  methods::SavedPolicy& saved = *loaded;
  CHECK(saved.method() == "ilpo");
  saved.check_fits(env->spec());
  envs::VectorEnv vec([] { return envs::make_env("CoinRun", kCoinRun64); },
                      envs::VectorEnvOptions{3, 1});
  vec.reset(21);
  std::vector<int> from_method, from_checkpoint;
  ilpo.act_greedy(vec, from_method);
  saved.act_greedy(vec, from_checkpoint);
  CHECK(from_checkpoint == from_method);
  const int single = saved.act_online(*env, obs);
  CHECK((single >= 0 && single < env->spec().num_actions));
  CHECK_THROWS_AS(saved.check_fits(envs::make_env("CartPole-v1")->spec()), InputError);

  // Vector networks on images, and image networks on vectors, are refused.
  o.net_kind = nets::NetKind::Mlp;
  CHECK_THROWS_AS(methods::IlpoMethod(o, env->spec(), {}), InputError);
  o.net_kind = nets::NetKind::Conv;
  CHECK_THROWS_AS(methods::IlpoMethod(o, envs::make_env("CartPole-v1")->spec(), {}), InputError);
}

TEST_CASE("BC and BCO with conv networks learn from CoinRun pixels and act on them",
          "[image][bc][bco]") {
  test::TempDir dir;
  const std::string path = collect_coinrun(dir, 120, 5);
  const data::TransitionSplit demos =
      data::split_by_episode(data::DemoDataset::load(path), {0.0, 0});
  auto env = envs::make_env("CoinRun", kCoinRun64);
  const envs::EnvSpec spec = env->spec();
  envs::VectorEnv vec([] { return envs::make_env("CoinRun", kCoinRun64); },
                      envs::VectorEnvOptions{3, 1});
  auto greedy_in_range = [&](methods::Method& method) {
    vec.reset(31);
    std::vector<int> actions;
    method.act_greedy(vec, actions);
    REQUIRE(actions.size() == 3);
    for (int a : actions) CHECK((a >= 0 && a < spec.num_actions));
  };

  methods::BcOptions bc_options;
  bc_options.net_kind = nets::NetKind::Conv;
  bc_options.normalize = false;
  bc_options.epochs = 2;
  bc_options.batch_size = 16;
  methods::BcMethod bc(bc_options, spec, {demos.train, demos.train});
  bc.train_offline();
  REQUIRE(bc.epoch_losses().size() == 2);
  CHECK(std::isfinite(bc.epoch_losses().back()));
  greedy_in_range(bc);
  // The saved conv policies act as the methods do (load_policy rebuilds them from the file).
  auto saved_acts_alike = [&](methods::Method& method, const std::string& sub) {
    const std::string saved_dir = dir / sub;
    std::filesystem::create_directories(saved_dir);
    method.save_checkpoint(saved_dir);
    const auto saved = methods::load_policy(saved_dir);
    saved->check_fits(spec);
    vec.reset(32);
    std::vector<int> from_method, from_file;
    method.act_greedy(vec, from_method);
    saved->act_greedy(vec, from_file);
    CHECK(from_file == from_method);
  };
  saved_acts_alike(bc, "bc");
  bc_options.normalize = true;  // standardising pixels is refused, as for ILPO
  CHECK_THROWS_AS(methods::BcMethod(bc_options, spec, {demos.train, demos.train}), InputError);

  methods::BcoOptions bco_options;
  bco_options.net_kind = nets::NetKind::Conv;
  bco_options.normalize = false;
  bco_options.pre_interactions = 8;
  bco_options.steps_per_iteration = 4;
  bco_options.inverse_updates = 3;
  bco_options.policy_updates = 3;
  bco_options.batch_size = 4;
  methods::BcoMethod bco(bco_options, spec, demos);
  bco.train_offline();
  // The paper's smaller BCO embedding on images: Conv15 -> lrelu -> Conv30, 30 x 16 x 16 at 64.
  CHECK(bco.policy()->encoder->embedding_size() == 30 * 16 * 16);
  envs::Observation obs = env->reset(9);
  envs::StepResult result;
  for (int t = 0; t < 12; ++t) {
    const int a = bco.act_online(*env, obs);
    REQUIRE((a >= 0 && a < spec.num_actions));
    env->step(a, result);
    bco.observe_online({obs, a, result});
    obs = result.terminated || result.truncated ? env->reset(10 + t) : result.observation;
  }
  // Phase 0 ends at 8 interactions, then one retraining every 4: iterations after 8 and 12.
  CHECK(test::metric(bco.metrics(), "bco_interactions") == 12);
  CHECK(test::metric(bco.metrics(), "bco_iterations") == 2);
  CHECK(std::isfinite(test::metric(bco.metrics(), "bco_inverse_loss")));
  greedy_in_range(bco);
  saved_acts_alike(bco, "bco");
}

// Step-1 and step-2 checkpoints: round trips give identical outputs; bad files fail clearly.
#include <filesystem>
#include <fstream>

#include <torch/torch.h>
#include <catch2/catch.hpp>

#include "core_test_utils.h"
#include "envs/input_error.h"
#include "ilpo/checkpoint/ilpo_checkpoint.h"

using namespace ilpo;

namespace {

nets::LatentModel trained_looking_model() {
  torch::manual_seed(3);
  nets::LatentModelOptions o;
  o.observation_shape = {4};
  o.latents = 3;
  o.decoder_hidden = 64;  // a non-default size must come back from the file
  nets::LatentModel model(o);
  model->fit_normalization(torch::randn({50, 4}) * 3 + 1, torch::randn({50, 4}) * 0.1);
  return model;
}

// The action remapping network for trained_looking_model's 4-D states: 3 latents, 5 actions.
nets::ActionRemap small_remap() {
  nets::ActionRemapOptions ro;
  ro.observation_shape = {4};
  ro.latents = 3;
  ro.num_actions = 5;
  return nets::ActionRemap(ro);
}

}  // namespace

TEST_CASE("a step-1 checkpoint keeps the authors' extra generator layer", "[ilpo][checkpoint]") {
  test::TempDir dir;
  torch::manual_seed(4);
  nets::LatentModelOptions o;
  o.observation_shape = {4};
  o.latents = 3;
  o.state_action_layer = true;
  nets::LatentModel model(o);
  model->eval();
  const std::string path = (dir.path() / "step1.pt").string();
  checkpoint::save_step1(path, model, methods::Step1Summary{});
  checkpoint::Step1Checkpoint loaded = checkpoint::load_step1(path);
  CHECK(loaded.model->options().state_action_layer);
  torch::NoGradGuard no_grad;
  const torch::Tensor s = torch::randn({6, 4});
  CHECK(torch::equal(model->forward(s).deltas, loaded.model->forward(s).deltas));
}

TEST_CASE("a step-1 checkpoint restores identical outputs and its summary", "[ilpo][checkpoint]") {
  test::TempDir dir;
  nets::LatentModel model = trained_looking_model();
  methods::Step1Summary summary;
  summary.epochs = 7;
  summary.steps = 1234;
  summary.batch_size = 32;
  summary.adam = {2e-4, 0.5, 0.999, 1e-8};
  summary.normalise = true;
  summary.seed = 0xfedcba9876543210ULL;  // above INT64_MAX: stored as its bit pattern
  summary.l_min = 0.25;
  summary.l_exp = 0.5;
  summary.val_l_exp = 0.75;
  summary.restarts = 3;
  summary.restart = 2;
  const std::string path = (dir.path() / "sub" / "step1.pt").string();
  checkpoint::save_step1(path, model, summary);
  CHECK(std::filesystem::is_regular_file(path));
  for (const auto& entry : std::filesystem::directory_iterator(dir.path() / "sub"))
    CHECK(entry.path().filename() == "step1.pt");  // no temporary left behind

  checkpoint::Step1Checkpoint loaded = checkpoint::load_step1(path);
  CHECK(loaded.model->options().latents == 3);
  CHECK(loaded.model->options().decoder_hidden == 64);
  CHECK(loaded.model->normalizes());
  CHECK(loaded.summary.epochs == 7);
  CHECK(loaded.summary.steps == 1234);
  CHECK(loaded.summary.seed == 0xfedcba9876543210ULL);
  CHECK(loaded.summary.normalise);
  CHECK(loaded.summary.adam.beta1 == 0.5);
  CHECK(loaded.summary.l_exp == 0.5);
  CHECK(std::isnan(loaded.summary.val_l_min));
  CHECK(loaded.summary.val_l_exp == 0.75);
  CHECK(loaded.summary.restarts == 3);
  CHECK(loaded.summary.restart == 2);

  torch::NoGradGuard no_grad;
  const torch::Tensor raw = torch::randn({9, 4});
  model->eval();
  const auto a = model->forward(model->to_model_states(raw));
  const auto b = loaded.model->forward(loaded.model->to_model_states(raw));
  CHECK(torch::equal(a.deltas, b.deltas));
  CHECK(torch::equal(a.logits, b.logits));
  CHECK(torch::equal(model->delta_norm->std(), loaded.model->delta_norm->std()));
}

TEST_CASE("a conv step-1 checkpoint keeps whether G has skip connections", "[ilpo][checkpoint]") {
  test::TempDir dir;
  for (const bool skips : {true, false}) {
    torch::manual_seed(4);
    nets::LatentModelOptions o;
    o.kind = nets::NetKind::Conv;
    o.observation_shape = {3, 16, 16};
    o.latents = 2;
    o.latent_embedding = 120;
    o.skip_connections = skips;
    nets::LatentModel model(o);
    const std::string path = dir / (skips ? "unet.pt" : "plain.pt");
    checkpoint::save_step1(path, model, {});
    checkpoint::Step1Checkpoint loaded = checkpoint::load_step1(path);
    CHECK(loaded.model->options().skip_connections == skips);
    torch::NoGradGuard no_grad;
    const torch::Tensor s = torch::rand({2, 3, 16, 16});
    CHECK(torch::equal(model->predict_deltas(s), loaded.model->predict_deltas(s)));
  }
}

TEST_CASE("a step-2 checkpoint restores both networks", "[ilpo][checkpoint]") {
  test::TempDir dir;
  nets::LatentModel model = trained_looking_model();
  nets::ActionRemap remap = small_remap();
  const std::string path = (dir.path() / "step2.pt").string();
  checkpoint::save_step2(path, model, methods::Step1Summary{}, remap, 42,
                         methods::LatentActing::Marginal);
  checkpoint::Step2Checkpoint loaded = checkpoint::load_step2(path);
  CHECK(loaded.remap_updates == 42);
  CHECK(loaded.acting == methods::LatentActing::Marginal);
  CHECK(loaded.remap->options().num_actions == 5);
  torch::NoGradGuard no_grad;
  const torch::Tensor s = torch::randn({6, 4});
  const torch::Tensor z = torch::tensor({0, 1, 2, 2, 1, 0}, torch::kInt64);
  CHECK(torch::equal(remap->forward(s, z), loaded.remap->forward(s, z)));
  CHECK(torch::equal(model->policy_logits(s), loaded.model->policy_logits(s)));
  CHECK(loaded.memory == nullptr);  // saved without one
  // A step-2 file is not a step-1 file.
  CHECK_THROWS_AS(checkpoint::load_step1(path), InputError);
}

TEST_CASE("a step-2 checkpoint keeps the outcome memory and its choices", "[ilpo][checkpoint]") {
  test::TempDir dir;
  nets::LatentModel model = trained_looking_model();
  nets::ActionRemap remap = small_remap();
  methods::OutcomeMemory memory(5, 2, 0.25, 1.5);
  const float here[2] = {1.0f, 2.0f}, there[2] = {-1.0f, 0.5f};
  memory.add(here, 4, 0.5f);
  memory.add(there, 1, 3.0f);
  memory.add(here, 2, 2.0f);
  const std::string path = (dir.path() / "step2.pt").string();
  checkpoint::save_step2(path, model, methods::Step1Summary{}, remap, 7,
                         methods::LatentActing::Marginal, &memory);
  const checkpoint::Step2Checkpoint loaded = checkpoint::load_step2(path);
  REQUIRE(loaded.memory != nullptr);
  CHECK(loaded.memory->radius() == 0.25);
  CHECK(loaded.memory->good_cost() == 1.5);
  CHECK(loaded.memory->embeddings() == memory.embeddings());
  CHECK(loaded.memory->actions() == memory.actions());
  CHECK(loaded.memory->costs() == memory.costs());
  const float scores[5] = {0.1f, 0.9f, 0.0f, 0.0f, 0.0f};
  CHECK(loaded.memory->choose(here, scores) == 4);
  CHECK(loaded.memory->choose(there, scores) == 0);  // 1 fitted badly: the best untried
}

TEST_CASE("bad checkpoint files are rejected with the path in the message", "[ilpo][checkpoint]") {
  test::TempDir dir;
  const std::string missing = (dir.path() / "nope.pt").string();
  CHECK_THROWS_WITH(checkpoint::load_step1(missing), Catch::Contains("nope.pt"));
  const std::string junk = (dir.path() / "junk.pt").string();
  std::ofstream(junk) << "not a checkpoint";
  CHECK_THROWS_AS(checkpoint::load_step1(junk), InputError);
  // A truncated file.
  const std::string good = (dir.path() / "good.pt").string();
  checkpoint::save_step1(good, trained_looking_model(), methods::Step1Summary{});
  const auto size = std::filesystem::file_size(good);
  std::filesystem::resize_file(good, size / 2);
  CHECK_THROWS_AS(checkpoint::load_step1(good), InputError);
}

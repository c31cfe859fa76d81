// Step-1 and step-2 checkpoints: round trips give identical outputs; bad files fail clearly.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include <torch/torch.h>
#include <catch2/catch.hpp>

#include "core_test_utils.h"
#include "base/input_error.h"
#include "ilpo/methods/ilpo/ilpo_checkpoint.h"
#include "stored_zip.h"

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
  summary.normalize = true;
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
  CHECK(loaded.summary.normalize);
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

// --- damaged files: every damage is refused with the file's name, or changes nothing

namespace {

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

/// A small step-2 checkpoint (narrow layers keep the file, and each damaged copy, small).
struct TinyStep2 {
  nets::LatentModel model;
  nets::ActionRemap remap;
  torch::Tensor states = torch::randn({5, 4});
  torch::Tensor latents = torch::tensor({0, 1, 2, 1, 0}, torch::kInt64);

  TinyStep2() : model(nullptr), remap(nullptr) {
    torch::manual_seed(11);
    nets::LatentModelOptions o;
    o.observation_shape = {4};
    o.latents = 3;
    o.encoder_hidden = o.embedding = o.latent_embedding = o.decoder_hidden = 8;
    model = nets::LatentModel(o);
    model->fit_normalization(torch::randn({20, 4}), torch::randn({20, 4}) * 0.1);
    model->eval();
    nets::ActionRemapOptions ro;
    ro.observation_shape = {4};
    ro.latents = 3;
    ro.num_actions = 2;
    ro.encoder_hidden = ro.embedding = ro.latent_embedding = ro.hidden1 = ro.hidden2 = 8;
    remap = nets::ActionRemap(ro);
    remap->eval();
    states = torch::randn({5, 4});
  }
  void save(const std::string& path) const {
    checkpoint::save_step2(path, model, methods::Step1Summary{}, remap, 9,
                           methods::LatentActing::ArgmaxLatent);
  }
  /// Whether `loaded` computes exactly what the saved networks compute.
  bool same_as(checkpoint::Step2Checkpoint& loaded) {
    torch::NoGradGuard no_grad;
    return loaded.remap_updates == 9 &&
           torch::equal(remap->forward(states, latents), loaded.remap->forward(states, latents)) &&
           torch::equal(model->policy_logits(states), loaded.model->policy_logits(states)) &&
           torch::equal(model->forward(states).deltas, loaded.model->forward(states).deltas);
  }
};

/// The error load_step2 gives, "" when it loads; anything but ilpo::InputError fails the test.
std::string load_error(const std::string& path, TinyStep2* expected = nullptr) {
  try {
    checkpoint::Step2Checkpoint loaded = checkpoint::load_step2(path);
    if (expected != nullptr && !expected->same_as(loaded)) return "loaded, but different";
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

/// `bytes` (a zip) with `change` applied to every entry whose name contains `part`.
template <typename Change>
std::string with_entries(const std::string& bytes, const std::string& part, Change change) {
  std::vector<test::ZipEntry> entries = test::read_stored_zip(bytes);
  int changed = 0;
  for (auto& e : entries)
    if (e.name.find(part) != std::string::npos) changed += change(e) ? 1 : 0;
  if (changed == 0) throw std::runtime_error("no entry " + part);
  return test::write_stored_zip(entries);
}

}  // namespace

TEST_CASE("damaged checkpoints are refused, naming the file and the entry", "[ilpo][checkpoint]") {
  test::TempDir dir;
  TinyStep2 tiny;
  const std::string good = dir / "good.pt";
  tiny.save(good);
  REQUIRE(load_error(good, &tiny).empty());
  const std::string bytes = file_bytes(good);
  const std::string step1 = dir / "step1.pt";
  checkpoint::save_step1(step1, tiny.model, methods::Step1Summary{});
  const std::string step1_bytes = file_bytes(step1);

  // The zip helper itself: rewriting every entry unchanged gives a file that loads the same.
  const std::string rewritten = dir / "rewritten.pt";
  write_bytes(rewritten, with_entries(bytes, "/", [](test::ZipEntry&) { return true; }));
  CHECK(load_error(rewritten, &tiny) == "");

  // The last tensor record (the zip lists data/0..N-1 in order).
  std::string last_tensor;
  for (const auto& e : test::read_stored_zip(bytes))
    if (e.name.find("/data/") != std::string::npos) last_tensor = e.name;
  REQUIRE_FALSE(last_tensor.empty());

  struct Case {
    std::string name, bytes, expect;
  };
  // Changes through the helper carry valid CRCs (a file rewritten by a zip tool); raw flips do not.
  auto empty = [](test::ZipEntry& e) { return e.replace(""), true; };
  auto halve = [](test::ZipEntry& e) {
    return e.replace(e.data.substr(0, e.data.size() / 2)), true;
  };
  auto garbage = [](test::ZipEntry& e) { return e.replace("garbage((("), true; };
  auto flip_inside = [&](const std::string& part) {
    std::string b = bytes;
    const auto entries = test::read_stored_zip(bytes);
    for (const auto& e : entries)
      if (e.name.find(part) != std::string::npos) {
        const size_t at = b.find(e.data);  // the entry's bytes as stored
        b[at + e.data.size() / 2] ^= 0x10;
        return b;
      }
    throw std::runtime_error("no entry " + part);
  };
  const std::vector<Case> cases = {
      {"tensor_empty", with_entries(bytes, last_tensor, empty), "damaged checkpoint: '"},
      {"tensor_half", with_entries(bytes, last_tensor, halve), "damaged checkpoint: '"},
      {"tensor_flipped", flip_inside(last_tensor), "does not match its CRC-32"},
      {"code_flipped", flip_inside("/code/__torch__.py"), "'archive/code/__torch__.py'"},
      {"pickle_flipped", flip_inside("data.pkl"), "'archive/data.pkl' does not match"},
      {"pickle_garbage", with_entries(bytes, "data.pkl", garbage), "not a readable"},
      {"pickle_of_step1",
       with_entries(bytes, "data.pkl",
                    [&](test::ZipEntry& e) {
                      for (const auto& other : test::read_stored_zip(step1_bytes))
                        if (other.name.find("data.pkl") != std::string::npos) e = other;
                      return true;
                    }),
       ""},
      {"code_garbage", with_entries(bytes, "/code/", garbage), "not a readable"},
      {"truncated", bytes.substr(0, bytes.size() / 2), "end-of-central-directory"},
      {"empty", "", "too short"},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const std::string path = dir / (c.name + ".pt");
    write_bytes(path, c.bytes);
    const std::string error = load_error(path);
    CHECK_THAT(error, Catch::Contains(path) && Catch::Contains(c.expect));
    CHECK_FALSE(error.empty());
  }
  // A directory, and a symbolic link loop, are no checkpoint either.
  CHECK_THAT(load_error(dir.path().string()), Catch::Contains("a directory"));
  const std::string loop = dir / "loop.pt";
  std::filesystem::create_symlink(loop, loop);
  CHECK_THAT(load_error(loop), Catch::Contains(loop));
}

TEST_CASE("random damage to a checkpoint is refused or changes nothing", "[ilpo][checkpoint]") {
  test::TempDir dir;
  TinyStep2 tiny;
  const std::string good = dir / "good.pt";
  tiny.save(good);
  const std::string bytes = file_bytes(good);
  std::mt19937_64 rng(2026);
  int refused = 0, unchanged = 0;
  const std::string path = dir / "mutant.pt";
  for (int i = 0; i < 300; ++i) {
    std::string mutant = bytes;
    switch (i % 3) {
      case 0:  // flip 1-8 bytes anywhere
        for (uint64_t k = 0, n = 1 + rng() % 8; k < n; ++k)
          mutant[rng() % mutant.size()] ^= static_cast<char>(1 + rng() % 255);
        break;
      case 1:  // cut the file short
        mutant.resize(rng() % mutant.size());
        break;
      default: {  // zero a run of bytes
        const size_t at = rng() % mutant.size();
        const size_t length = std::min<size_t>(1 + rng() % 256, mutant.size() - at);
        std::fill_n(mutant.begin() + static_cast<std::ptrdiff_t>(at), length, '\0');
      }
    }
    write_bytes(path, mutant);
    const std::string error = load_error(path, &tiny);
    INFO("mutant " << i << ": " << error);
    CHECK(error != "loaded, but different");
    if (error.empty())
      ++unchanged;
    else {
      CHECK_THAT(error, Catch::Contains(path));
      ++refused;
    }
  }
  WARN(refused << " mutants refused, " << unchanged << " loaded unchanged");
  CHECK(refused > 150);
}

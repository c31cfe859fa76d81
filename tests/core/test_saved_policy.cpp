// methods::load_policy, the one loader of saved policies (`ilpo eval`, `envs render --policy`, the
// Python bridge): it finds the method from the file's format tag, rebuilds its networks from the
// file alone, and refuses anything else with one line naming the file. The conv policies of
// ILPO, BC and BCO are loaded in test_image_ilpo.cpp, LAPO's in test_lapo.cpp.
#include <filesystem>
#include <fstream>

#include <torch/torch.h>
#include <catch2/catch.hpp>

#include "base/input_error.h"
#include "base/missing_file_error.h"
#include "core_test_utils.h"
#include "envs/registry.h"
#include "envs/vector_env.h"
#include "ilpo/eval/greedy_eval.h"
#include "ilpo/methods/bc/bc_method.h"
#include "ilpo/methods/ilpo/ilpo_checkpoint.h"
#include "ilpo/methods/ilpo/ilpo_method.h"
#include "ilpo/methods/saved_policy.h"

using namespace ilpo;
using Catch::Matchers::Contains;

namespace {

std::unique_ptr<methods::BcMethod> trained_bc() {
  methods::BcOptions o;
  o.epochs = 2;
  o.seed = 4;
  auto bc = std::make_unique<methods::BcMethod>(
      o, test::cartpole_spec(),
      data::TransitionSplit{test::cartpole_demos(1500, 0.0, 1), test::cartpole_demos(300, 0.0, 2)});
  bc->train_offline();
  return bc;
}

std::string load_error(const std::string& path) {
  try {
    methods::load_policy(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("load_policy finds BC's policy in bc.pt or its seed directory; it plays as BC does",
          "[saved_policy][bc]") {
  const auto bc = trained_bc();
  test::TempDir dir;
  bc->save_checkpoint(dir.path().string());
  const envs::VectorEnv::Factory make = [] { return envs::make_env("CartPole-v1"); };
  const auto from_method = eval::evaluate_greedy(*bc, make, {6, 30, 1});
  for (const std::string& path : {dir.path().string(), dir / methods::BcMethod::kCheckpointFile}) {
    const auto saved = methods::load_policy(path);
    CHECK(saved->method() == "bc");
    CHECK(saved->name() == "bc-checkpoint");
    CHECK(saved->path() == dir / methods::BcMethod::kCheckpointFile);
    CHECK(saved->num_actions() == 2);
    CHECK(saved->observation_space().dtype == envs::ObsDtype::Float32);
    CHECK(saved->observation_space().shape == std::vector<int64_t>{4});
    CHECK_FALSE(saved->learns_online());
    saved->check_fits(test::cartpole_spec());
    const auto from_file = eval::evaluate_greedy(*saved, make, {6, 30, 1});
    CHECK(from_file.returns == from_method.returns);
    // Raw rows (the bridge's path) give the batch's actions.
    envs::VectorEnv vec(make, {5, 1});
    vec.reset(3);
    std::vector<int> batch, raw;
    saved->act_greedy(vec, batch);
    saved->act(vec.observations().values.data(), 5, raw);
    CHECK(raw == batch);
  }
  const auto saved = methods::load_policy(dir.path().string());
  try {
    saved->check_fits(envs::make_env("Acrobot-v1")->spec());
    FAIL("a CartPole policy fits Acrobot");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains("does not fit Acrobot-v1's observations") &&
                             Contains("float32[4]") && Contains("float32[6]"));
  }
  envs::EnvSpec three_actions = test::cartpole_spec();
  three_actions.num_actions = 3;
  CHECK_THROWS_WITH(saved->check_fits(three_actions), Contains("checkpoint has 2 actions"));
}

TEST_CASE("load_policy refuses what holds no policy with one line naming the file",
          "[saved_policy]") {
  test::TempDir dir;
  // Missing files and folders without a policy are MissingFileError (FileNotFoundError in Python).
  CHECK_THROWS_AS(methods::load_policy(dir / "nothing.pt"), MissingFileError);
  CHECK_THAT(load_error(dir / "nothing.pt"), Contains("nothing.pt: no such checkpoint file"));
  CHECK_THROWS_AS(methods::load_policy(dir.path().string()), MissingFileError);
  CHECK_THAT(load_error(dir.path().string()),
             Contains("no saved policy here (looked for ilpo_step2.pt, bc.pt, bco.pt, lapo.pt)"));

  std::ofstream(dir / "text.pt") << "not an archive";
  CHECK_THAT(load_error(dir / "text.pt"), Contains("text.pt"));

  // An archive without a format tag: what bc, bco and lapo wrote before their files named them.
  const auto bc = trained_bc();
  {
    torch::serialize::OutputArchive root, policy;
    bc->policy()->save(policy);
    root.write("policy", policy);
    root.save_to(dir / "old_bc.pt");
  }
  CHECK_THAT(load_error(dir / "old_bc.pt"), Contains("old_bc.pt: not a saved ilpo policy"));

  // A step-1 checkpoint is ILPO's, but holds no policy.
  methods::IlpoOptions o;
  o.step1_epochs = 1;
  methods::IlpoMethod ilpo(o, test::cartpole_spec(),
                           data::TransitionSplit{test::cartpole_demos(600, 0.25, 1),
                                                 test::cartpole_demos(200, 0.25, 2)});
  ilpo.train_offline();
  ilpo.save_offline(dir / "ilpo_step1.pt");
  CHECK_THAT(load_error(dir / "ilpo_step1.pt"),
             Contains("format 'ilpo.step1' holds no policy") && Contains("ilpo.step2, ilpo.bc"));

  // Two policies in one seed directory: the caller names the file.
  const std::string both = dir / "both";
  std::filesystem::create_directories(both);
  bc->save_checkpoint(both);
  std::filesystem::copy_file(dir / "old_bc.pt", both + "/bco.pt");
  CHECK_THAT(load_error(both), Contains("several saved policies (bc.pt, bco.pt)"));
  // ... and a BC file under BCO's name is refused by its tag, not misread.
  CHECK_THAT(load_error(both + "/bco.pt"), Contains("not a saved ilpo policy"));
}

// `ilpo predictions`: the Figure 5 grid of an image model's latent predictions, drawn from a real
// CoinRun dataset and a real conv step-1 checkpoint; bad inputs exit 2 and write nothing. The
// same run's policy also plays an episode through `ilpo envs render --policy`.
#include <filesystem>

#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>

#include "cli_support.h"

namespace fs = std::filesystem;

namespace {

/// A real run's seed_0 directory: `config` (empty: the built-in default) trained for one short
/// epoch on `dataset`, with a few step-2 interactions (the predictions only need its step-1
/// checkpoint).
std::string tiny_run(const TempDir& dir, const std::string& name, const std::string& config,
                     const std::string& dataset) {
  const std::string out = dir.str() + "/" + name;
  const CommandResult r =
      run_ilpo("run " + config + " --set seeds=1 --set threads=1 --set demos.path=" + dataset +
               " --set ilpo.epochs=1 --set ilpo.batch_size=8 --set schedule.interactions=2 " +
               // 40 steps leave no validation episode, which the outcome memory (and so the
               // reset on a misfit) needs.
               "--set ilpo.outcome_memory=false --set ilpo.reset_on_misfit=false " +
               "--set schedule.eval_every=2 --set schedule.eval_episodes=1 --out " + out);
  INFO(r.output);
  REQUIRE(r.status == 0);
  return out + "/seed_0";
}

}  // namespace

TEST_CASE("ilpo predictions draws s, s' and every latent's prediction per row", "[cli][image]") {
  TempDir dir("predictions");
  const std::string dataset = dir.str() + "/coinrun";
  REQUIRE(run_ilpo("collect --env CoinRun --env-param resolution=64,num_levels=1 --expert planner "
                   "--steps 40 --clean-episodes 0 --out " +
                   dataset)
              .status == 0);
  const std::string run =
      tiny_run(dir, "coinrun-run", data_file("../../configs/coinrun_easy_cpu.yaml"), dataset);
  const std::string model = run + "/ilpo_step1.pt";
  const std::string out = dir.str() + "/figure5.png";

  const CommandResult ok =
      run_ilpo("predictions " + run + " --dataset " + dataset + " --rows 3 --scale 2 --out " + out);
  INFO(ok.output);
  REQUIRE(ok.status == 0);
  const cv::Mat image = cv::imread(out);
  REQUIRE(!image.empty());
  // 2 + |Z| = 7 columns (the config's |Z| = 5) of 128-pixel tiles with 4-pixel gaps; a title
  // strip and 3 captioned rows.
  CHECK(image.cols == 7 * (128 + 4));
  CHECK(image.rows == 18 + 3 * (128 + 16 + 4));
  // The tiles hold the frames, not a blank canvas: the first tile is not all white.
  const cv::Mat first = image(cv::Rect(0, 18, 128, 128));
  CHECK(cv::countNonZero(first.reshape(1) != 255) > 1000);

  // The same run's saved policy plays a rendered episode (`envs render --policy RUN/seed_S`).
  const CommandResult played =
      run_ilpo("envs render --env CoinRun --env-param resolution=64,num_levels=1 --policy " + run +
               " --max-steps 5 --video " + dir.str() + "/episode.avi");
  INFO(played.output);
  CHECK(played.status == 0);
  CHECK(played.output.find("policy " + run) != std::string::npos);
  CHECK(played.output.find("after 5 steps; actions 0:") != std::string::npos);

  // Bad inputs: one line, exit 2, nothing written.
  const auto refused = [&](const std::string& args, const std::string& says) {
    const std::string target = dir.str() + "/refused.png";
    const CommandResult r = run_ilpo("predictions " + args + " --out " + target);
    INFO(r.output);
    CHECK(r.status == 2);
    CHECK(r.output.find(says) != std::string::npos);
    CHECK(!fs::exists(target));
  };
  refused(dir.str() + "/missing.pt --dataset " + dataset, "no such checkpoint file");
  const std::string cartpole = dir.str() + "/cartpole";
  REQUIRE(run_ilpo("collect --env CartPole-v1 --steps 100 --clean-episodes 0 --out " + cartpole)
              .status == 0);
  refused(
      tiny_run(dir, "cartpole-run", "", cartpole) + " --dataset " + dataset,  // built-in CartPole
      "predictions are drawn for image (conv) models");
  refused(model + " --dataset " + cartpole, cartpole);
  refused(model + " --dataset " + dir.str() + "/no-dataset", "no-dataset");
  CHECK(run_ilpo("predictions " + model + " --dataset " + dataset + " --out " + dir.str() +
                 "/figure.jpg")
            .status == 2);
}

// `ilpo predictions CHECKPOINT --dataset DIR --out FILE.png`: the paper's Figure 5 view of a
// trained image model. For a few demonstration transitions it draws, one row each, the state s,
// the true next state s', and s + G(E_p(s), z) for every latent z, captioned with π(z|s); the
// latent that step 2 would label the transition with (closest in E_p space) is framed in green.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "envs/env_spec.h"
#include "experiments/cli/cli_checks.h"
#include "experiments/cli/commands.h"
#include "ilpo/checkpoint/checkpoint_path.h"
#include "ilpo/data/image_subset.h"
#include "ilpo/methods/ilpo/ilpo_checkpoint.h"
#include "ilpo/methods/ilpo/ilpo_method.h"
#include "ilpo/methods/ilpo/latent_labeling.h"

namespace ilpo::cli {

namespace {

struct PredictionsArgs {
  std::string checkpoint;
  std::string dataset;
  std::string out;
  int64_t rows = 4;
  uint64_t seed = 0;
  int scale = 2;
  std::string device = "cpu";
};

constexpr int kHeader = 18;   // pixels of column titles above the grid
constexpr int kCaption = 16;  // pixels of caption under each tile
constexpr int kGap = 4;

/// One C x H x W float image in [0, 1] (RGB) as a BGR tile, each pixel scale x scale.
cv::Mat to_tile(const torch::Tensor& chw, int scale) {
  const torch::Tensor hwc = (chw.clamp(0, 1) * 255).round().to(torch::kUInt8).permute({1, 2, 0});
  const torch::Tensor rgb = hwc.contiguous().cpu();
  cv::Mat image(static_cast<int>(rgb.size(0)), static_cast<int>(rgb.size(1)), CV_8UC3,
                rgb.data_ptr<uint8_t>());
  cv::Mat bgr, scaled;
  cv::cvtColor(image, bgr, cv::COLOR_RGB2BGR);  // copies out of the tensor
  cv::resize(bgr, scaled, cv::Size(), scale, scale, cv::INTER_NEAREST);
  return scaled;
}

void put_text(cv::Mat& canvas, const std::string& text, int x, int y) {
  cv::putText(canvas, text, cv::Point(x, y), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(20, 20, 20),
              1, cv::LINE_AA);
}

void run_predictions(const PredictionsArgs& args) {
  if (std::filesystem::path(args.out).extension() != ".png")
    throw InputError("predictions: --out " + args.out + " must name a .png file");
  const std::string path =
      checkpoint::checkpoint_path(args.checkpoint, methods::IlpoMethod::kStep1CheckpointFile);
  const torch::Device device(args.device);
  checkpoint::Step1Checkpoint loaded = checkpoint::load_step1(path, device);
  nets::LatentModelImpl& model = *loaded.model;
  const auto& shape = model.options().observation_shape;
  if (model.options().kind != nets::NetKind::Conv)
    throw InputError(path + ": holds an " + std::string(nets::to_string(model.options().kind)) +
                     " model; predictions are drawn for image (conv) models");

  const data::Transitions sample =
      data::load_image_transitions(args.dataset, {}, args.rows, args.seed);
  const std::vector<int64_t> frame_shape = sample.states.sizes().slice(1).vec();  // C x H x W
  if (frame_shape != shape)
    throw InputError(args.dataset + ": frames are " + envs::shape_text(frame_shape) +
                     " (C x H x W) but the model in " + path + " reads " + envs::shape_text(shape));

  model.eval();
  torch::NoGradGuard no_grad;
  const torch::Tensor s = sample.states.to(device), s2 = sample.next_states.to(device);
  const torch::Tensor model_states = model.to_model_states(s);
  const torch::Tensor predicted =
      model.predicted_next_states(s, model.predict_deltas(model_states)).cpu();  // N x Z x ...
  const torch::Tensor policy = torch::softmax(model.policy_logits(model_states), 1).cpu();
  const torch::Tensor labels =
      methods::closest_latents(model, s, s2, methods::LabelDistance::Auto).cpu();

  const int64_t n = sample.states.size(0), z = predicted.size(1);
  const int tile_h = static_cast<int>(shape[1]) * args.scale,
            tile_w = static_cast<int>(shape[2]) * args.scale;
  const int columns = static_cast<int>(z) + 2;
  const int cell_w = tile_w + kGap, cell_h = tile_h + kCaption + kGap;
  cv::Mat canvas(kHeader + static_cast<int>(n) * cell_h, columns * cell_w, CV_8UC3,
                 cv::Scalar(255, 255, 255));
  put_text(canvas, "s", 2, kHeader - 5);
  put_text(canvas, "s' (true)", cell_w + 2, kHeader - 5);
  for (int64_t k = 0; k < z; ++k)
    put_text(canvas, "s + G(z=" + std::to_string(k) + ")", (2 + static_cast<int>(k)) * cell_w + 2,
             kHeader - 5);
  for (int64_t row = 0; row < n; ++row) {
    const int y = kHeader + static_cast<int>(row) * cell_h;
    const auto place = [&](const torch::Tensor& image, int column) {
      to_tile(image, args.scale).copyTo(canvas(cv::Rect(column * cell_w, y, tile_w, tile_h)));
    };
    place(sample.states[row].cpu(), 0);
    place(sample.next_states[row].cpu(), 1);
    put_text(canvas, "a=" + std::to_string(sample.actions[row].item<int64_t>()), cell_w + 2,
             y + tile_h + kCaption - 4);
    const int64_t label = labels[row].item<int64_t>();
    for (int64_t k = 0; k < z; ++k) {
      const int column = 2 + static_cast<int>(k);
      place(predicted[row][k], column);
      char caption[32];
      std::snprintf(caption, sizeof caption, "pi %.2f", policy[row][k].item<double>());
      put_text(canvas, caption, column * cell_w + 2, y + tile_h + kCaption - 4);
      if (k == label)
        cv::rectangle(canvas, cv::Rect(column * cell_w, y, tile_w, tile_h), cv::Scalar(40, 180, 40),
                      2);
    }
  }
  std::vector<uchar> png;
  if (!cv::imencode(".png", canvas, png)) throw InputError("predictions: cannot encode the PNG");
  ilpo::write_file_atomically(args.out, std::string(png.begin(), png.end()));
  std::printf("wrote %s: %lld transitions x (s, s', %lld latent predictions)\n", args.out.c_str(),
              static_cast<long long>(n), static_cast<long long>(z));
}

}  // namespace

void add_predictions_command(CLI::App& app) {
  auto args = std::make_shared<PredictionsArgs>();
  auto* cmd = app.add_subcommand(
      "predictions",
      "draw an image model's |Z| next-state predictions for demonstration frames (Figure 5)");
  cmd->add_option("checkpoint", args->checkpoint, "ilpo_step1.pt, or a run's seed_S directory")
      ->required();
  cmd->add_option("--dataset", args->dataset, "image dataset directory (frames to predict from)")
      ->required();
  cmd->add_option("--out", args->out, "PNG file to write")->required();
  cmd->add_option("--rows", args->rows, "transitions drawn, one row each (a seeded sample)")
      ->check(CLI::Range(int64_t{1}, int64_t{64}));
  cmd->add_option("--seed", args->seed, "which transitions are sampled")->check(kSeed);
  cmd->add_option("--scale", args->scale, "each pixel drawn as scale x scale")
      ->check(CLI::Range(1, 8));
  cmd->add_option("--device", args->device, "cpu or cuda");
  cmd->callback([args] { run_predictions(*args); });
}

}  // namespace ilpo::cli

// `ilpo envs render`: save a frame of an image environment, or record an episode of a policy
// (the env's expert, random actions, or any method's saved policy) as a video or, without a
// usable codec, as PNG frames.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include "base/input_error.h"
#include "envs/env_params.h"
#include "envs/experts/expert.h"
#include "envs/random.h"
#include "envs/registry.h"
#include "experiments/cli/cli_checks.h"
#include "experiments/cli/commands.h"
#include "ilpo/methods/saved_policy.h"

namespace ilpo::cli {

namespace {

struct RenderArgs {
  std::string env;
  std::vector<std::string> env_params;
  int level = -1;
  uint64_t seed = 0;
  std::string out;
  std::string video;
  std::string policy;  // empty: the env's first expert, else random
  int scale = 1;
  double fps = 15;
  int max_steps = 0;  // 0: the env's time limit
  bool print_actions = false;
};

/// An RGB observation as a BGR image (OpenCV's order), each pixel repeated scale x scale.
cv::Mat to_bgr(const envs::Observation& obs, int height, int width, int scale) {
  cv::Mat image(height * scale, width * scale, CV_8UC3);
  for (int y = 0; y < image.rows; ++y) {
    uint8_t* dst = image.ptr<uint8_t>(y);
    const uint8_t* src = obs.pixels.data() + static_cast<size_t>(y / scale) * width * 3;
    for (int x = 0; x < image.cols; ++x) {
      const uint8_t* p = src + (x / scale) * 3;
      dst[3 * x] = p[2];
      dst[3 * x + 1] = p[1];
      dst[3 * x + 2] = p[0];
    }
  }
  return image;
}

envs::EnvParams env_params(const RenderArgs& args) {
  envs::EnvParams params;
  for (const std::string& text : args.env_params)
    for (const auto& [key, value] : envs::parse_env_params(text)) params[key] = value;
  if (args.level >= 0) {
    bool has_levels = false;
    for (const auto& p : envs::env_registry().find(args.env).params)
      has_levels = has_levels || p.name == "start_level";
    if (!has_levels) throw InputError("render: " + args.env + " has no levels (--level)");
    params["start_level"] = std::to_string(args.level);
    params["num_levels"] = "1";
  }
  return params;
}

void save_png(const std::string& path, const cv::Mat& image) {
  if (!cv::imwrite(path, image)) throw InputError("render: cannot write " + path);
}

/// Frames go to a video file, or to numbered PNGs in a directory when no codec opens.
class FrameSink {
 public:
  FrameSink(const std::string& path, double fps, cv::Size size) : path_(path) {
    const std::string ext = std::filesystem::path(path).extension().string();
    const int fourcc = ext == ".avi" ? cv::VideoWriter::fourcc('M', 'J', 'P', 'G')
                                     : cv::VideoWriter::fourcc('m', 'p', '4', 'v');
    writer_.open(path, fourcc, fps, size);
    if (!writer_.isOpened()) {
      std::filesystem::path dir = path;
      dir.replace_extension();
      dir += "_frames";
      frames_dir_ = dir.string();
      std::filesystem::create_directories(frames_dir_);
      std::fprintf(stderr, "render: no video codec for %s; writing PNG frames to %s/\n",
                   path.c_str(), frames_dir_.c_str());
    }
  }
  void add(const cv::Mat& frame) {
    if (writer_.isOpened()) {
      writer_.write(frame);
    } else {
      char name[32];
      std::snprintf(name, sizeof name, "/frame_%05d.png", count_);
      save_png(frames_dir_ + name, frame);
    }
    ++count_;
  }
  std::string where() const { return writer_.isOpened() ? path_ : frames_dir_ + "/"; }
  int count() const { return count_; }

 private:
  std::string path_, frames_dir_;
  cv::VideoWriter writer_;
  int count_ = 0;
};

void run_render(const RenderArgs& args) {
  if (args.out.empty() && args.video.empty())
    throw InputError("render: give --out FILE.png, --video FILE.mp4, or both");
  auto env = envs::make_env(args.env, env_params(args));
  const envs::ObservationSpace& space = env->spec().observation_space;
  if (space.dtype != envs::ObsDtype::UInt8 || space.shape.size() != 3 || space.shape[2] != 3)
    throw InputError("render: " + args.env + " does not observe RGB images");
  const int height = static_cast<int>(space.shape[0]), width = static_cast<int>(space.shape[1]);

  envs::Observation obs = env->reset(args.seed);
  if (!args.out.empty()) {
    save_png(args.out, to_bgr(obs, height, width, args.scale));
    std::printf("wrote %s (%dx%d, scale %d)\n", args.out.c_str(), width, height, args.scale);
  }
  if (args.video.empty()) return;

  std::string policy = args.policy;
  if (policy.empty()) {
    const auto experts = envs::expert_names(args.env);
    policy = experts.empty() ? "random" : experts.front();
  }
  // A path on disk is a saved policy (a checkpoint or a run's seed directory).
  std::unique_ptr<methods::SavedPolicy> saved;
  std::unique_ptr<envs::Expert> expert;
  if (std::filesystem::exists(policy)) {
    saved = methods::load_policy(policy);
    saved->check_fits(env->spec());
  } else if (policy != "random") {
    expert = envs::make_expert(policy, env->spec());
  }
  envs::Rng rng(args.seed);
  std::vector<int> action_counts(static_cast<size_t>(env->spec().num_actions), 0);
  std::string taken;  // the episode's actions, comma-separated (what `ilpo labels --walk` reads)

  FrameSink sink(args.video, args.fps, cv::Size(width * args.scale, height * args.scale));
  sink.add(to_bgr(obs, height, width, args.scale));
  if (expert) expert->begin_episode();
  envs::StepResult r;
  double episode_return = 0;
  const int limit = args.max_steps > 0 ? args.max_steps : env->spec().max_episode_steps;
  int steps = 0;
  do {
    const int action = saved    ? saved->act_online(*env, obs)
                       : expert ? expert->act(*env, obs)
                                : rng.uniform_int(env->spec().num_actions);
    ++action_counts[static_cast<size_t>(action)];
    if (args.print_actions) taken += (taken.empty() ? "" : ",") + std::to_string(action);
    env->step(action, r);
    episode_return += r.reward;
    std::swap(obs, r.observation);
    sink.add(to_bgr(obs, height, width, args.scale));
    ++steps;
  } while (!r.terminated && !r.truncated && steps < limit);
  std::string counts;
  for (size_t a = 0; a < action_counts.size(); ++a)
    counts += (a ? " " : "") + std::to_string(a) + ":" + std::to_string(action_counts[a]);
  std::printf("wrote %s: %d frames, policy %s, return %g, %s after %d steps; actions %s\n",
              sink.where().c_str(), sink.count(), policy.c_str(), episode_return,
              r.terminated ? "terminated" : (r.truncated ? "truncated" : "stopped"), steps,
              counts.c_str());
  if (args.print_actions) std::printf("actions taken: %s\n", taken.c_str());
}

}  // namespace

void add_render_command(CLI::App& app) {
  CLI::App* envs_cmd = app.get_subcommand("envs");
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = envs_cmd->add_subcommand(
      "render", "save a frame of an image environment, or record an episode as a video");
  cmd->add_option("--env", args->env, "environment name")->required();
  cmd->add_option("--env-param", args->env_params, "key=value,... environment parameters")
      ->allow_extra_args(false);
  cmd->add_option("--level", args->level, "play this level only (start_level=N, num_levels=1)")
      ->check(kNonNegative);
  cmd->add_option("--seed", args->seed, "reset seed (picks the level when --level is not set)")
      ->check(kSeed)
      ->capture_default_str();
  cmd->add_option("--out", args->out, "PNG file for the first frame");
  cmd->add_option("--video", args->video,
                  "video file (.mp4, .avi) of one episode; PNG frames if no codec opens");
  cmd->add_option("--policy", args->policy,
                  "who plays the video: an expert name, 'random', or a saved policy (a "
                  "checkpoint such as ilpo_step2.pt or bc.pt, or a run's seed_S directory; "
                  "default: the env's expert)");
  cmd->add_option("--scale", args->scale, "enlarge frames by this integer factor")
      ->check(CLI::Range(1, 16))
      ->capture_default_str();
  cmd->add_option("--fps", args->fps, "video frame rate")->check(kPositive)->capture_default_str();
  cmd->add_flag("--print-actions", args->print_actions,
                "also print the episode's actions in order (the form `ilpo labels --walk` reads)");
  cmd->add_option("--max-steps", args->max_steps, "stop the video after this many steps (0: off)")
      ->check(kNonNegative);
  cmd->callback([args] { run_render(*args); });
}

}  // namespace ilpo::cli

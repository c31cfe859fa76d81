// `ilpo labels RUN/seed_S --env NAME [--walk A,B,...]`: which latent step 2 would label each
// action's outcome with, at the reset state and at the states a fixed action sequence reaches.
// When several actions share a latent at a state, step 2 cannot learn which of them the latent
// means there; this is how the CoinRun spawn problem was found (README, Figure 5). Given a run's
// seed directory with step 2's checkpoint, it also prints the remap's action for each latent.
// `--oracle` instead plays an episode with a remap that knows every outcome: step 1's ceiling.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>
#include <utility>

#include <torch/torch.h>

#include "base/input_error.h"
#include "envs/registry.h"
#include "experiments/cli/cli_checks.h"
#include "experiments/cli/commands.h"
#include "ilpo/checkpoint/checkpoint_path.h"
#include "ilpo/common/device.h"
#include "ilpo/common/observation_tensor.h"
#include "ilpo/methods/ilpo/checkpoint_policy.h"
#include "ilpo/methods/ilpo/ilpo_checkpoint.h"
#include "ilpo/methods/ilpo/ilpo_method.h"
#include "ilpo/methods/ilpo/latent_labeling.h"

namespace ilpo::cli {

namespace {

struct LabelsArgs {
  std::string checkpoint;
  std::string env;
  std::string env_params;
  std::string walk;  // comma-separated action indices
  uint64_t seed = 0;
  std::string distance = "auto";
  std::string device = "cpu";
  bool distances = false;    // also print each outcome's distance to every latent's prediction
  bool remap_table = false;  // also print π_ξ(a | z, s) in full and the greedy action's scores
  std::string oracle;        // "expected" or "likeliest": play one episode as a remap that knows
                             // every action's outcome would
  int max_steps = 0;         // the oracle's episode cap; 0: the env's own limit
};

std::vector<int> parse_walk(const std::string& text, int num_actions) {
  std::vector<int> actions;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    size_t used = 0;
    int a = -1;
    try {
      a = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || a < 0 || a >= num_actions)
      throw InputError("--walk: '" + item + "' is not an action index in 0.." +
                       std::to_string(num_actions - 1));
    actions.push_back(a);
  }
  return actions;
}

// One observation as a network input row, 1 x ..., on `device`.
torch::Tensor observation_row(const envs::Env& env, const envs::Observation& o,
                              const torch::Device& device) {
  return common::observation_tensor(o, 1, env.spec().observation_space, device);
}

// Every action's outcome from the env's current state `s` (its observation_row), each action
// stepped on a clone. Returns the next states |A| x ... and their label distances to every
// latent's prediction, |A| x |Z|. (Labelling the |A| outcomes as one batch measured no faster on
// this CPU.)
std::pair<torch::Tensor, torch::Tensor> every_action_outcome(nets::LatentModelImpl& model,
                                                             const envs::Env& env,
                                                             const torch::Tensor& s,
                                                             methods::LabelDistance distance) {
  std::vector<torch::Tensor> next, distances;
  for (int a = 0; a < env.spec().num_actions; ++a) {
    next.push_back(observation_row(env, env.clone()->step(a).observation, s.device()));
    distances.push_back(methods::latent_distances(model, s, next.back(), distance));
  }
  return {torch::cat(next), torch::cat(distances)};
}

// Step 1's ceiling: one episode acted as a remap would that knew every action's outcome at every
// state, as step 2 would learn from unlimited interactions. At each state it tries every action
// on a clone and measures d(a, z), the label distance from a's outcome to latent z's prediction.
// `expected` takes argmin_a Σ_z π(z|s) log(1 + d(a, z)); `likeliest` takes argmin_a d(a, z*) for
// z* = argmax π(z|s). (Hard labels would tie: a jump up and a jump to the right get the same
// latent, and in the air every action does.) If this policy fails, no step 2 can succeed with
// these step-1 models; if it succeeds, step 2 is what falls short.
void play_oracle(nets::LatentModelImpl& model, envs::Env& env, uint64_t seed,
                 methods::LabelDistance distance, bool expected, int max_steps,
                 const torch::Device& device) {
  envs::Observation observation = env.reset(seed);
  double total = 0.0;
  std::string actions;
  for (int t = 0;; ++t) {
    const torch::Tensor s = observation_row(env, observation, device);
    const torch::Tensor pz = methods::latent_probabilities(model, s)[0];
    const int64_t likeliest = pz.argmax().item<int64_t>();
    const torch::Tensor d = every_action_outcome(model, env, s, distance).second;
    // Each action's cost: |A|.
    const torch::Tensor cost =
        expected ? methods::latent_policy_fit(d, pz) : d.select(1, likeliest);
    const int best = static_cast<int>(cost.argmin().item<int64_t>());
    const envs::StepResult r = env.step(best);
    total += r.reward;
    actions += (t ? "," : "") + std::to_string(best);
    const bool capped = max_steps > 0 && t + 1 >= max_steps;
    if (r.terminated || r.truncated || capped) {
      std::printf("oracle (%s): return %g after %d steps (%s)\nactions: %s\n",
                  expected ? "expected" : "likeliest", total, t + 1,
                  r.terminated  ? "terminated"
                  : r.truncated ? "truncated"
                                : "stopped at --max-steps",
                  actions.c_str());
      return;
    }
    observation = r.observation;
  }
}

void run_labels(const LabelsArgs& args) {
  const std::string path =
      checkpoint::checkpoint_path(args.checkpoint, methods::IlpoMethod::kStep1CheckpointFile);
  const methods::LabelDistance distance = methods::parse_label_distance(args.distance);
  const torch::Device device = common::resolve_device(args.device);
  auto env = envs::make_env(args.env, envs::parse_env_params(args.env_params));
  const envs::EnvSpec& spec = env->spec();
  const std::vector<int> walk = parse_walk(args.walk, spec.num_actions);
  checkpoint::Step1Checkpoint loaded = checkpoint::load_step1(path, device);
  nets::LatentModelImpl& model = *loaded.model;
  if (model.options().observation_shape !=
      common::network_observation_shape(spec.observation_space))
    throw InputError(path + ": the model reads observations of another shape than " + args.env +
                     "'s");
  // A seed directory with step 2's checkpoint too: also print what its remap does per latent.
  std::optional<checkpoint::Step2Checkpoint> step2;
  const std::filesystem::path step2_file =
      std::filesystem::path(args.checkpoint) / methods::IlpoMethod::kStep2CheckpointFile;
  if (std::filesystem::is_directory(args.checkpoint) && std::filesystem::exists(step2_file))
    step2 = checkpoint::load_step2(step2_file.string(), device);
  if (args.remap_table && !step2)
    throw InputError("--remap-table: " + args.checkpoint + " is not a run's seed directory with " +
                     methods::IlpoMethod::kStep2CheckpointFile);
  torch::NoGradGuard no_grad;
  model.eval();
  if (args.oracle.empty() && args.max_steps > 0)
    throw InputError("--max-steps caps the --oracle's episode: add --oracle");
  if (!args.oracle.empty()) {
    if (!walk.empty()) throw InputError("--oracle plays its own episode: drop --walk");
    play_oracle(model, *env, args.seed, distance, args.oracle == "expected", args.max_steps,
                device);
    return;
  }
  std::printf(
      "%s on %s (reset seed %llu): per state, pi(z|s), then for each action the latent "
      "its outcome is labelled with (%s distance) and sum |s' - s|\n",
      path.c_str(), args.env.c_str(), static_cast<unsigned long long>(args.seed),
      methods::to_string(
          methods::resolve_label_distance(distance, model.options().kind == nets::NetKind::Conv)));
  envs::Observation observation = env->reset(args.seed);
  for (size_t t = 0; t <= walk.size(); ++t) {
    const torch::Tensor s = observation_row(*env, observation, device);
    const torch::Tensor pz = methods::latent_probabilities(model, s)[0];
    std::printf("step %zu  pi(z|s):", t);
    for (int64_t z = 0; z < pz.size(0); ++z) std::printf(" %.2f", pz[z].item<double>());
    std::printf("  | labels:");
    const auto [next_states, distances_on_device] = every_action_outcome(model, *env, s, distance);
    const torch::Tensor distances = distances_on_device.cpu();
    const torch::Tensor change = (next_states - s).abs().flatten(1).sum(1).cpu();
    for (int a = 0; a < spec.num_actions; ++a)
      std::printf(" a%d->z%lld (%.1f)", a,
                  static_cast<long long>(distances[a].argmin().item<int64_t>()),
                  change[a].item<double>());
    torch::Tensor probs;  // π_ξ(a | z, s): |Z| x |A|
    if (step2) {
      // For every z: its most likely action and that action's probability.
      const int64_t latents = step2->model->num_latents();
      probs =
          torch::softmax(step2->remap->all_latent_logits(step2->model->to_model_states(s))[0], 1)
              .cpu();
      std::printf("  | remap:");
      for (int64_t z = 0; z < latents; ++z) {
        const int64_t a = probs[z].argmax().item<int64_t>();
        std::printf(" z%lld->a%lld (%.2f)", static_cast<long long>(z), static_cast<long long>(a),
                    probs[z][a].item<double>());
      }
    }
    std::printf("\n");
    if (args.remap_table) {
      for (int64_t z = 0; z < probs.size(0); ++z) {
        std::printf("    remap z%lld -> a0..:", static_cast<long long>(z));
        for (int64_t a = 0; a < probs.size(1); ++a)
          std::printf(" %.2f", probs[z][a].item<double>());
        std::printf("\n");
      }
      const torch::Tensor scores =
          methods::ilpo_action_scores(*step2->model, *step2->remap, s, step2->acting)[0].cpu();
      std::printf("    greedy scores (%s):", methods::to_string(step2->acting));
      for (int64_t a = 0; a < scores.size(0); ++a) std::printf(" %.3g", scores[a].item<double>());
      std::printf("\n");
    }
    if (args.distances)
      for (int a = 0; a < spec.num_actions; ++a) {
        std::printf("    a%d distance to z0..:", a);
        const torch::Tensor d = distances[a];
        for (int64_t z = 0; z < d.size(0); ++z) std::printf(" %.4g", d[z].item<double>());
        std::printf("\n");
      }
    if (t == walk.size()) break;
    const envs::StepResult r = env->step(walk[t]);
    if (r.terminated || r.truncated) {
      std::printf("the episode ended after step %zu of the walk\n", t + 1);
      break;
    }
    observation = r.observation;
  }
}

}  // namespace

void add_labels_command(CLI::App& app) {
  auto args = std::make_shared<LabelsArgs>();
  auto* cmd = app.add_subcommand(
      "labels", "step 2's latent label for each action's outcome at states of an episode");
  cmd->add_option("checkpoint", args->checkpoint,
                  "ilpo_step1.pt, or a run's seed_S directory (then also the remap of its "
                  "ilpo_step2.pt)")
      ->required();
  cmd->add_option("--env", args->env, "environment name")->required();
  cmd->add_option("--env-param", args->env_params, "key=value,... environment parameters");
  cmd->add_option("--walk", args->walk,
                  "action indices to take after the reset, e.g. 1,1,1,5; each state on the way "
                  "is labelled too");
  cmd->add_option("--seed", args->seed, "the episode's reset seed")->check(kSeed);
  cmd->add_option("--distance", args->distance, "label distance: auto, state or embedding")
      ->check(CLI::IsMember({"auto", "state", "embedding"}));
  cmd->add_option("--device", args->device, "cpu or cuda");
  cmd->add_flag("--distances", args->distances,
                "also print each outcome's squared distance to every latent's prediction");
  cmd->add_flag("--remap-table", args->remap_table,
                "with step 2's checkpoint: also print pi_xi(a|z,s) for every latent and action, "
                "and the scores the greedy action is the argmax of");
  cmd->add_option("--oracle", args->oracle,
                  "play one episode as a remap that knew every action's outcome would, and print "
                  "its return (step 1's ceiling): expected (argmin_a sum_z pi(z|s) log(1 + d)) "
                  "or likeliest (argmin_a d to argmax pi(z|s)'s prediction)")
      ->check(CLI::IsMember({"expected", "likeliest"}));
  cmd->add_option("--max-steps", args->max_steps,
                  "with --oracle: stop its episode after this many steps (default: the env's "
                  "own limit)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([args] { run_labels(*args); });
}

}  // namespace ilpo::cli

#pragma once
/// Every hyperparameter of ILPO in one struct (no LibTorch here, so the runner's config layer can
/// include it cheaply). Defaults follow the paper's vector setting.

#include <cstdint>
#include <string>

#include "base/input_error.h"
#include "ilpo/common/adam_config.h"
#include "ilpo/nets/net_kind.h"
#include "ilpo/nets/weight_init.h"

namespace ilpo::methods {

/// How step 2 finds the closest latent for an observed transition (s, s').
enum class LabelDistance {
  /// argmin_z || s' - (s + G(E_p(s), z)) ||, measured in the model's coordinates: when the model
  /// normalises, each dimension of Δ is divided by its std (the same metric L_min assigns by).
  State,
  /// argmin_z || E_p(s') - E_p(s + G(E_p(s), z)) ||.
  Embedding,
  /// The default for the observation kind: Embedding for images (where a pixel distance is
  /// dominated by whatever moved most, e.g. the scrolling background), State for vectors.
  Auto,
};

inline const char* to_string(LabelDistance d) {
  return d == LabelDistance::State ? "state" : d == LabelDistance::Embedding ? "embedding" : "auto";
}
/// "auto", "state" or "embedding"; throws ilpo::InputError otherwise.
inline LabelDistance parse_label_distance(const std::string& name) {
  if (name == "state") return LabelDistance::State;
  if (name == "embedding") return LabelDistance::Embedding;
  if (name == "auto") return LabelDistance::Auto;
  throw InputError("label_distance '" + name + "': expected auto, state or embedding");
}
/// Auto resolved for the observations: Embedding for images, State for vectors.
inline LabelDistance resolve_label_distance(LabelDistance d, bool image_observations) {
  if (d != LabelDistance::Auto) return d;
  return image_observations ? LabelDistance::Embedding : LabelDistance::State;
}

/// How the greedy policy turns π(z|s) and π_ξ(a | z, s) into an action.
enum class LatentActing {
  /// z* = argmax_z π(z|s), then a = argmax_a π_ξ(a | z*, s) (the paper's rule).
  ArgmaxLatent,
  /// a = argmax_a Σ_z π(z|s) π_ξ(a | z, s): the policy π(a|s) as the mixture over latents. It
  /// differs where π(z|s) is split between latents that map to the same action, or where the
  /// likeliest latent's actions are themselves split (several actions produce it).
  Marginal,
};

inline const char* to_string(LatentActing a) {
  return a == LatentActing::ArgmaxLatent ? "argmax_latent" : "marginal";
}
/// "argmax_latent" or "marginal"; throws ilpo::InputError otherwise.
inline LatentActing parse_latent_acting(const std::string& name) {
  if (name == "argmax_latent") return LatentActing::ArgmaxLatent;
  if (name == "marginal") return LatentActing::Marginal;
  throw InputError("act '" + name + "': expected argmax_latent or marginal");
}

struct IlpoOptions {
  // --- model
  int latent_actions = 0;  ///< |Z|; 0 means the environment's number of actions
  /// Mlp for vector observations; Conv (the paper's conv/deconv networks) for images, which
  /// read H x W x C uint8 observations as C x H x W floats in [0, 1].
  nets::NetKind net_kind = nets::NetKind::Mlp;
  /// Conv: U-Net skip connections from E_p into G (nets::GeneratorOptions::skip_connections).
  bool skip_connections = true;
  /// Mlp: G's extra linear layer after the concatenation, as in the authors' code
  /// (nets::GeneratorOptions::state_action_layer).
  bool state_action_layer = false;
  /// Initial weights of every network (E_p, G, π, π_ξ): LibTorch's, or the authors' code's.
  nets::WeightInit init = nets::WeightInit::Default;

  // --- step 1 (offline): L_min + L_exp on the demonstrations
  int step1_epochs = 5;
  int64_t step1_batch_size = 32;
  common::AdamConfig step1_adam{2e-4, 0.5, 0.999, 1e-8};
  /// Standardise states and Δ per dimension by the training set's mean/std before step 1. The
  /// statistics are stored in the model (and its checkpoint), so step 2 uses them too.
  bool normalize = false;
  /// Train step 1 this many times from different initial weights (and data orders) and keep the
  /// model with the lowest L_min + L_exp on the validation demonstrations: the step-1 objective
  /// on held-out data, which a latent policy collapsed onto one latent fails on L_exp. Restart 0
  /// is the single run's model. Needs validation demonstrations when > 1.
  int step1_restarts = 1;
  /// Non-empty: train_offline() loads this step-1 checkpoint instead of training. Its |Z| and
  /// normalisation must agree with latent_actions (when set) and normalize; the step-1 training
  /// fields above are then not used (the checkpoint records the ones it was trained with).
  std::string step1_checkpoint;
  /// Train step 1 once (the first seed) and load it for every later seed's step 2. The runner
  /// does this (MethodRegistration::share_offline_key); the method itself never reads it.
  bool share_step1 = false;

  // --- step 2 (online): action remapping
  int64_t step2_batch_size = 32;  ///< also the buffer size at which updates start
  common::AdamConfig step2_adam{2e-3, 0.9, 0.999, 1e-8};
  double epsilon = 0.2;  ///< probability of a uniformly random action in act_online
  /// Weight each remap row by 1 / P(a_t | s_t) under the ε-greedy policy that chose it, so that
  /// π_ξ(a | z, s) estimates which action produces z from s as if actions were drawn uniformly.
  /// Without it a state the greedy policy is stuck in fills the buffer with one repeated action,
  /// and the remap learns that action even for latents it never produces there (CoinRun's
  /// spawn: README, Figure 5).
  bool remap_importance_weights = false;
  LabelDistance label_distance = LabelDistance::Auto;
  /// Act through an OutcomeMemory of how well each tried action's outcome fitted the latent
  /// policy at the states the agent has been in, trying untried actions where none fitted; the
  /// parametric policy (acting, below) decides elsewhere. Needs validation demonstrations, which
  /// set its two thresholds.
  bool outcome_memory = false;
  /// With the outcome memory: the remap learns only from transitions whose outcome fitted the
  /// latent policy as well as a typical demonstration (the memory's good-fit threshold). Every
  /// transition gets a closest latent, even one whose outcome no latent policy would choose (a
  /// drift left in mid-air), and the remap generalises those rows to the states the memory has
  /// not seen, where it alone decides (README, Figure 5).
  bool remap_fitting_rows = false;
  /// With the outcome memory: ask the runner to end the training episode right after a
  /// transition that did not fit (its cost above the good-fit threshold) at a state where some
  /// action is still untried there. The next episode takes the known actions that fitted back to
  /// that state and tries the next untried one, instead of spending the rest of the episode
  /// wherever the misfit led (CoinRun: a jump that lands short leaves the agent in states no
  /// demonstration visits). A reset costs no interaction, as with schedule.train_episode_steps:
  /// it assumes the environment can be restarted at will.
  bool reset_on_misfit = false;
  /// The greedy action, while learning (the 1 - ε part) and when evaluated; saved with step 2.
  LatentActing act = LatentActing::ArgmaxLatent;

  // --- runtime
  int threads = 1;  ///< LibTorch intra-op threads (process-wide setting)
  uint64_t seed = 0;
  std::string device = "cpu";  ///< "cpu", "cuda", "cuda:N" or "auto" (CUDA when usable)
};

/// Throws ilpo::InputError naming the first field out of range.
void validate(const IlpoOptions& options);

}  // namespace ilpo::methods

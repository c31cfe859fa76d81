#pragma once
/// Every hyperparameter of LAPO, Latent Action Policies (Schmidt and Jiang, "Learning to Act
/// without Actions", ICLR 2024), in one struct (no LibTorch, so the runner's config layer can
/// include it cheaply). "Authors' code" is schmidtdominik/LAPO (lapo/config.yaml and the stage
/// scripts); the paper's Procgen settings are scaled down here for 2- to 6-dimensional classic
/// control states and a 1,000-interaction online budget, and each such choice says so.

#include <cstdint>
#include <string>

#include "ilpo/common/adam_config.h"
#include "ilpo/nets/net_kind.h"

namespace ilpo::methods {

struct LapoOptions {
  /// Only mlp (vector observations) is implemented; conv is refused with an InputError (the
  /// forward model would need an image decoder conditioned on a continuous latent).
  nets::NetKind net_kind = nets::NetKind::Mlp;
  /// Width of every hidden layer of the inverse model, forward model and latent policy (two
  /// hidden layers each). Chosen here: 128, the width of this project's other MLPs.
  int64_t hidden = 128;

  // Latent action z and its vector-quantised bottleneck.
  /// Size of z. Chosen here: 16 (the authors' code uses 128 = 2 codebooks x 4 latents x 16 for
  /// 64x64 images; a 4-dimensional state's change needs far less).
  int64_t latent_dim = 16;
  /// Product quantisation: z is split into num_codebooks equal parts, each quantised by its own
  /// codebook (authors' code: 2). latent_dim must be a multiple of it.
  int64_t num_codebooks = 2;
  /// Entries per codebook (authors' code: num_embs 64).
  int64_t codebook_size = 64;
  /// β of the commitment loss β ||z_e - sg(e)||² (authors' code: 0.05; the VQ-VAE paper: 0.25).
  double commitment_cost = 0.05;
  /// Codebook updated by exponential moving averages of its assigned encoder outputs (authors'
  /// code) instead of by the gradient of the codebook loss ||sg(z_e) - e||² (VQ-VAE's default).
  bool ema = true;
  double ema_decay = 0.999;  ///< authors' code: 0.999

  // Stage 1: inverse model q(z | s, s') and forward model p(s' | s, z), trained jointly.
  /// Passes over the training demonstrations. Chosen here for the CPU budget: 20 passes of 50,000
  /// transitions at batch 128 are about 7,800 steps (the authors' code: 50,000 steps).
  int64_t stage1_epochs = 20;
  int64_t batch_size = 128;  ///< stage 1 and the latent policy (authors' code: 128 both)
  common::AdamConfig adam{3e-4, 0.9, 0.999, 1e-8};  ///< stage 1 (authors' code: lr 3e-4)
  /// Gradient-norm clip of stage 1's steps (authors' code: 2). 0 disables it.
  double grad_clip = 2.0;

  // Latent policy π(z | s), behavioural cloning on the inverse model's latents.
  /// Passes over the training demonstrations. Chosen here: 20 (authors' code: 60,000 steps).
  int64_t policy_epochs = 20;
  common::AdamConfig policy_adam{2e-4, 0.9, 0.999, 1e-8};  ///< authors' code: lr 2e-4
  /// What the latent policy regresses and the decoder reads: the inverse model's quantised
  /// latent z_q (true) or its continuous output z_e before quantisation (false, the authors'
  /// code: stage 2 regresses "la", not "la_q", and the online decoder reads "la" too).
  bool quantized_latents = false;

  // Stage 2 online: decoder π(a | z, s) trained on the agent's own transitions.
  /// Rows per decoder update; updates start once the buffer holds one batch. Chosen here: 32
  /// with lr 2e-3, the setting of ILPO's step-2 remap network, so both learn online alike (the
  /// authors' code retrains its decoder from scratch on batches of 512 with Adam's default lr).
  int64_t decoder_batch_size = 32;
  common::AdamConfig decoder_adam{2e-3, 0.9, 0.999, 1e-8};
  /// Whether the decoder reads the state as well as z: π(a | z, s) (true, chosen here: an
  /// action's effect on s' - s can depend on s) or π(a | z) (false, the authors' code, whose
  /// decoder maps the latent alone to action logits and so carries what it learns at the states
  /// the agent has visited over to every other state).
  bool decoder_reads_state = true;
  int64_t decoder_hidden1 = 64;  ///< decoder MLP widths (chosen here: ILPO's remap head)
  int64_t decoder_hidden2 = 32;
  /// Decoder steps per observed transition once a batch is stored (ILPO's step 2: 1).
  int64_t decoder_updates = 1;
  /// Probability of a uniformly random action while training online (ILPO's ε, so both spend
  /// the same budget on exploration).
  double epsilon = 0.2;
  /// Standardise states per dimension by the demonstrations' state mean and std, and the forward
  /// model's target s' - s by the demonstrations' change statistics. Uses demonstration states
  /// only, never actions.
  bool normalize = true;
  double leak = 0.2;  ///< negative slope of the leaky ReLUs (this project's networks: 0.2)

  int threads = 1;  ///< LibTorch intra-op threads (process-wide setting)
  uint64_t seed = 0;
  std::string device = "cpu";  ///< "cpu", "cuda", "cuda:N" or "auto"
};

/// Throws ilpo::InputError naming the first field out of range.
void validate(const LapoOptions& options);

}  // namespace ilpo::methods

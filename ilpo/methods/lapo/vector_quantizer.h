#pragma once
/// The vector-quantised bottleneck of LAPO's inverse model (VQ-VAE, van den Oord et al. 2017),
/// with product quantisation: a latent z_e of `dim` values is split into `num_codebooks` equal
/// parts, and part k is replaced by its nearest entry (Euclidean) of codebook k.
///
///  - forward value: z_q = the chosen entries; gradient: straight-through, dz_q/dz_e = I, so the
///    forward model's loss reaches the encoder as if there were no bottleneck;
///  - commitment loss β · mean((z_e - sg(z_q))²), which pulls the encoder towards its codes;
///  - codebook loss mean((sg(z_e) - z_q)²), which pulls the codes towards the encoder's outputs
///    (only without EMA: with `ema` the codebook is a buffer moved by exponential moving
///    averages of the encoder outputs assigned to each entry, with Laplace-smoothed counts).
///    The averages start as if each entry had been assigned its own initial value once (count
///    1, sum = the entry): with zero counts, as in the authors' code, the first update divides
///    every unassigned entry by a near-zero count and throws it far out of use.
/// Means run over every element of the batch's latents, as torch's mse_loss does.

#include <cstdint>

#include <torch/nn/module.h>
#include <torch/nn/pimpl.h>

namespace ilpo::methods {

struct VectorQuantizerOptions {
  int64_t dim = 16;  ///< size of z_e and z_q (a multiple of num_codebooks)
  int64_t num_codebooks = 2;
  int64_t codebook_size = 64;
  double commitment_cost = 0.05;
  bool ema = true;
  double ema_decay = 0.999;
  double ema_epsilon = 1e-5;  ///< Laplace smoothing of the EMA counts
};

struct QuantizerOutput {
  torch::Tensor quantized;        ///< z_q with the straight-through gradient, B x dim
  torch::Tensor indices;          ///< chosen entry per codebook, int64 B x num_codebooks
  torch::Tensor commitment_loss;  ///< β · mean((z_e - sg(z_q))²), scalar
  torch::Tensor codebook_loss;    ///< mean((sg(z_e) - z_q)²), scalar; zero with EMA
};

class VectorQuantizerImpl : public torch::nn::Module {
 public:
  /// Throws ilpo::InputError for sizes that do not fit. The codebook starts uniform in
  /// ±5/codebook_size (the authors' code's initialisation).
  explicit VectorQuantizerImpl(const VectorQuantizerOptions& options);
  /// Quantises `latents` (B x dim). In training mode with EMA it then updates the codebook from
  /// this batch's assignments (the returned values and losses read the entries before it).
  QuantizerOutput forward(const torch::Tensor& latents);
  /// The codebook entries for `indices` (int64 B x num_codebooks), concatenated: B x dim.
  torch::Tensor lookup(const torch::Tensor& indices) const;
  /// Codebooks, num_codebooks x codebook_size x part (a parameter without EMA, else a buffer).
  const torch::Tensor& codebook() const { return codebook_; }
  /// Replaces the codebook's values (tests; same shape). With EMA the averages restart there.
  void set_codebook(const torch::Tensor& values);
  const VectorQuantizerOptions& options() const { return options_; }
  int64_t part() const { return options_.dim / options_.num_codebooks; }

 private:
  torch::Tensor nearest(const torch::Tensor& parts) const;  // B x N x P -> B x N
  void ema_update(const torch::Tensor& parts, const torch::Tensor& indices);

  VectorQuantizerOptions options_;
  torch::Tensor codebook_, ema_count_, ema_sum_;
};
TORCH_MODULE(VectorQuantizer);

/// Usage of the codes over a set of rows' indices (int64 B x num_codebooks): the perplexity of
/// each codebook's empirical distribution, exp(entropy), averaged over codebooks, and the number
/// of distinct index tuples.
struct CodeUsage {
  double perplexity = 0.0;
  int64_t distinct = 0;
};
CodeUsage code_usage(const torch::Tensor& indices, int64_t codebook_size);

}  // namespace ilpo::methods

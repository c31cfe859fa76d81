#pragma once
/// LAPO's four networks for vector observations. Each carries its own state standardiser
/// (identity until fitted), so every module of a checkpoint reads raw states.
///  - inverse model q(z | s, s'): concat(s, s') -> FC(h) -> lrelu -> FC(h) -> lrelu -> FC(latent)
///    = z_e, then the vector quantiser -> z_q;
///  - forward model p(s' | s, z): concat(s, z_q) -> FC(h) -> lrelu -> FC(h) -> lrelu -> FC(D),
///    the predicted change s' - s in standardised change coordinates (delta_norm);
///  - latent policy π(z | s): s -> FC(h) -> lrelu -> FC(h) -> lrelu -> FC(latent);
///  - decoder π(a | z, s): concat(z, s) -> FC(h1) -> lrelu -> FC(h2) -> lrelu -> FC(|A|), logits
///    (z alone with decoder_reads_state false).

#include <cstdint>

#include <torch/nn/module.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/pimpl.h>

#include "ilpo/methods/lapo/vector_quantizer.h"
#include "ilpo/nets/standardizer.h"

namespace ilpo::methods {

struct LapoNetworkOptions {
  int64_t state_dim = 4;
  int64_t num_actions = 2;
  int64_t hidden = 128;
  int64_t decoder_hidden1 = 64, decoder_hidden2 = 32;
  bool decoder_reads_state = true;  ///< false: the decoder ignores its state argument
  double leak = 0.2;
  VectorQuantizerOptions quantizer;  ///< its dim is the latent size
  int64_t latent_dim() const { return quantizer.dim; }
};

struct InverseOutput {
  torch::Tensor continuous;  ///< z_e, B x latent
  QuantizerOutput quantized;
};

class LapoInverseModelImpl : public torch::nn::Module {
 public:
  explicit LapoInverseModelImpl(const LapoNetworkOptions& options);
  /// Raw states and next states, B x D each.
  InverseOutput forward(const torch::Tensor& raw_states, const torch::Tensor& raw_next_states);
  nets::Standardizer state_norm{nullptr};
  VectorQuantizer quantizer{nullptr};

 private:
  double leak_;
  torch::nn::Linear fc1{nullptr}, fc2{nullptr}, fc_out{nullptr};
};
TORCH_MODULE(LapoInverseModel);

class LapoForwardModelImpl : public torch::nn::Module {
 public:
  explicit LapoForwardModelImpl(const LapoNetworkOptions& options);
  /// Predicted standardised change for raw states B x D and latents B x latent.
  torch::Tensor forward(const torch::Tensor& raw_states, const torch::Tensor& latents);
  /// The regression target: delta_norm(s' - s).
  torch::Tensor target(const torch::Tensor& raw_states, const torch::Tensor& raw_next_states);
  nets::Standardizer state_norm{nullptr}, delta_norm{nullptr};

 private:
  double leak_;
  torch::nn::Linear fc1{nullptr}, fc2{nullptr}, fc_out{nullptr};
};
TORCH_MODULE(LapoForwardModel);

class LapoLatentPolicyImpl : public torch::nn::Module {
 public:
  explicit LapoLatentPolicyImpl(const LapoNetworkOptions& options);
  torch::Tensor forward(const torch::Tensor& raw_states);  ///< B x latent
  nets::Standardizer state_norm{nullptr};

 private:
  double leak_;
  torch::nn::Linear fc1{nullptr}, fc2{nullptr}, fc_out{nullptr};
};
TORCH_MODULE(LapoLatentPolicy);

class LapoDecoderImpl : public torch::nn::Module {
 public:
  explicit LapoDecoderImpl(const LapoNetworkOptions& options);
  /// Action logits B x |A| for latents B x latent at raw states B x D.
  torch::Tensor forward(const torch::Tensor& latents, const torch::Tensor& raw_states);
  nets::Standardizer state_norm{nullptr};

 private:
  double leak_;
  bool reads_state_;
  torch::nn::Linear fc1{nullptr}, fc2{nullptr}, fc_out{nullptr};
};
TORCH_MODULE(LapoDecoder);

}  // namespace ilpo::methods

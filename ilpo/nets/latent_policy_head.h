#pragma once
/// The latent policy π(z|s) of step 1: lrelu(E_p(s)) -> FC(|Z|). Returns logits; apply softmax
/// where probabilities are needed. The same head serves every encoder variant.

#include <cstdint>

#include <torch/nn/module.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/pimpl.h>

namespace ilpo::nets {

struct LatentPolicyHeadOptions {
  int64_t embedding = 256;  ///< size of E_p(s)
  int64_t latents = 2;      ///< |Z|
  double leak = 0.2;
};

class LatentPolicyHeadImpl : public torch::nn::Module {
 public:
  explicit LatentPolicyHeadImpl(const LatentPolicyHeadOptions& options);
  /// B x embedding -> logits B x |Z|.
  torch::Tensor forward(const torch::Tensor& embedding);
  const LatentPolicyHeadOptions& options() const { return options_; }

 private:
  LatentPolicyHeadOptions options_;
  torch::nn::Linear fc{nullptr};
};
TORCH_MODULE(LatentPolicyHead);

}  // namespace ilpo::nets

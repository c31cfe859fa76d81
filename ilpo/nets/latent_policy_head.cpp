#include "ilpo/nets/latent_policy_head.h"

#include <torch/torch.h>

namespace ilpo::nets {

LatentPolicyHeadImpl::LatentPolicyHeadImpl(const LatentPolicyHeadOptions& options)
    : options_(options) {
  fc = register_module("fc", torch::nn::Linear(options.embedding, options.latents));
}

torch::Tensor LatentPolicyHeadImpl::forward(const torch::Tensor& embedding) {
  return fc(torch::leaky_relu(embedding, options_.leak));
}

}  // namespace ilpo::nets

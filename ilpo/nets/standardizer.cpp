#include "ilpo/nets/standardizer.h"

#include <torch/torch.h>

#include "base/input_error.h"

namespace ilpo::nets {

StandardizerImpl::StandardizerImpl(const StandardizerOptions& options) : options_(options) {
  if (options.size < 1) throw InputError("standardizer: size must be at least 1");
  mean_ = register_buffer("mean", torch::zeros({options.size}));
  std_ = register_buffer("std", torch::ones({options.size}));
}

torch::Tensor StandardizerImpl::flat(const torch::Tensor& x) const {
  return x.reshape({-1, options_.size});
}

void StandardizerImpl::fit(const torch::Tensor& samples) {
  torch::NoGradGuard no_grad;
  const torch::Tensor rows = flat(samples).to(torch::kFloat64);
  set(rows.mean(0), rows.std(0, /*unbiased=*/false));
}

void StandardizerImpl::set(const torch::Tensor& mean, const torch::Tensor& std) {
  if (mean.numel() != options_.size || std.numel() != options_.size)
    throw InputError("standardizer: expected " + std::to_string(options_.size) +
                     " statistics, got " + std::to_string(mean.numel()) + " and " +
                     std::to_string(std.numel()));
  torch::NoGradGuard no_grad;
  mean_.copy_(mean.reshape({-1}).to(mean_.options()));
  std_.copy_(std.reshape({-1}).to(std_.options()).clamp_min(options_.min_std));
}

torch::Tensor StandardizerImpl::forward(const torch::Tensor& x) {
  const auto sizes = x.sizes();
  return ((flat(x) - mean_) / std_).reshape(sizes);
}

torch::Tensor StandardizerImpl::inverse(const torch::Tensor& y) {
  const auto sizes = y.sizes();
  return torch::addcmul(mean_, flat(y), std_).reshape(sizes);
}

torch::Tensor StandardizerImpl::inverse_scale(const torch::Tensor& y) {
  const auto sizes = y.sizes();
  return (flat(y) * std_).reshape(sizes);
}

}  // namespace ilpo::nets

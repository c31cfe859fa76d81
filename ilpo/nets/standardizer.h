#pragma once
/// Per-element standardisation (x - mean) / std with the statistics kept as module buffers, so
/// they travel with `.to(device)` and with the module's checkpoint. Identity until fitted.

#include <cstdint>

#include <torch/nn/module.h>
#include <torch/nn/pimpl.h>

namespace ilpo::nets {

struct StandardizerOptions {
  int64_t size = 0;       ///< elements per sample (trailing dimensions flatten to this)
  double min_std = 1e-6;  ///< floor for std, so constant elements do not divide by zero
};

class StandardizerImpl : public torch::nn::Module {
 public:
  explicit StandardizerImpl(const StandardizerOptions& options);
  /// Sets the statistics to the per-element mean and (population) std of `samples` (N x size...).
  void fit(const torch::Tensor& samples);
  /// Sets the statistics directly; both have `size` elements.
  void set(const torch::Tensor& mean, const torch::Tensor& std);
  /// (x - mean) / std over the trailing elements; leading dimensions are free.
  torch::Tensor forward(const torch::Tensor& x);
  /// y * std + mean, the inverse of forward.
  torch::Tensor inverse(const torch::Tensor& y);
  /// y * std: maps a difference of standardised values back (no mean).
  torch::Tensor inverse_scale(const torch::Tensor& y);
  const torch::Tensor& mean() const { return mean_; }
  const torch::Tensor& std() const { return std_; }
  const StandardizerOptions& options() const { return options_; }

 private:
  torch::Tensor flat(const torch::Tensor& x) const;
  StandardizerOptions options_;
  torch::Tensor mean_, std_;
};
TORCH_MODULE(Standardizer);

}  // namespace ilpo::nets

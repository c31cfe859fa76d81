#pragma once
/// Adam over parameters that live in one flat buffer.
///
/// The constructor moves the parameters' data into one contiguous buffer (each parameter becomes
/// a view of it, keeping its identity in its module) and gives them gradients that are views of a
/// second buffer. A step is then a handful of vectorised operations on the whole buffer instead
/// of a handful per parameter, which is most of a step's cost for networks as small as ILPO's.
/// The update is torch::optim::Adam's (no weight decay, no AMSGrad).
///
/// Rules that keep the buffers shared: construct it after moving the module to its device; clear
/// gradients with `zero_grad()` here or `Module::zero_grad()` (which zeroes in place), never by
/// resetting them to undefined; load weights into a module before building its optimiser.

#include <cstdint>
#include <vector>

#include <torch/types.h>

#include "ilpo/common/adam_config.h"

namespace ilpo::common {

class FlatAdam {
 public:
  /// All parameters must share one device and dtype. Throws ilpo::InputError for a bad config.
  FlatAdam(std::vector<torch::Tensor> parameters, AdamConfig config);

  void zero_grad();
  void step();

  int64_t steps() const { return steps_; }
  int64_t size() const { return params_.numel(); }
  const AdamConfig& config() const { return config_; }

 private:
  AdamConfig config_;
  std::vector<torch::Tensor> parameters_;
  torch::Tensor params_, grads_, exp_avg_, exp_avg_sq_, denom_;
  int64_t steps_ = 0;
};

}  // namespace ilpo::common

#include "ilpo/common/adam.h"

#include <torch/torch.h>

#include "base/input_error.h"

namespace ilpo::common {

torch::optim::AdamOptions to_adam_options(const AdamConfig& config) {
  if (!(config.lr > 0.0)) throw InputError("adam: lr must be positive");
  if (!(config.beta1 >= 0.0 && config.beta1 < 1.0) || !(config.beta2 >= 0.0 && config.beta2 < 1.0))
    throw InputError("adam: betas must lie in [0, 1)");
  return torch::optim::AdamOptions(config.lr)
      .betas(std::make_tuple(config.beta1, config.beta2))
      .eps(config.eps);
}

}  // namespace ilpo::common

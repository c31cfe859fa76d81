#pragma once
/// Builds LibTorch's Adam from an AdamConfig.

#include <torch/optim/adam.h>

#include "ilpo/common/adam_config.h"

namespace ilpo::common {

torch::optim::AdamOptions to_adam_options(const AdamConfig& config);

}  // namespace ilpo::common

#pragma once
/// Range checks shared by the methods' option validators.

#include <string>

#include "base/input_error.h"
#include "ilpo/common/adam_config.h"

namespace ilpo::methods {

/// Throws InputError("METHOD: WHAT") unless `ok`.
inline void require_option(bool ok, const std::string& method, const std::string& what) {
  if (!ok) throw InputError(method + ": " + what);
}

inline void require_valid_adam(const common::AdamConfig& adam, const std::string& method) {
  require_option(adam.lr > 0.0, method, "Adam lr must be positive");
  require_option(adam.beta1 >= 0.0 && adam.beta1 < 1.0 && adam.beta2 >= 0.0 && adam.beta2 < 1.0,
                 method, "Adam betas must lie in [0, 1)");
  require_option(adam.eps > 0.0, method, "Adam eps must be positive");
}

}  // namespace ilpo::methods

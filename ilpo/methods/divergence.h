#pragma once
/// A training run that has diverged (a NaN or infinite loss, exploding parameters) cannot recover;
/// methods throw DivergenceError so that the runner records the reason and stops that run, and a
/// sweep goes on with its other runs. Kept free of LibTorch: callers pass plain numbers.

#include <cmath>
#include <stdexcept>
#include <string>

namespace ilpo::methods {

class DivergenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws DivergenceError("WHAT is VALUE (not finite)") when `value` is NaN or infinite.
inline void require_finite(double value, const std::string& what) {
  if (!std::isfinite(value))
    throw DivergenceError(what + " is " + std::to_string(value) + " (not finite)");
}

}  // namespace ilpo::methods

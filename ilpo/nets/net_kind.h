#pragma once
/// Which architecture family a network uses: fully connected for vector observations, or the
/// convolutional/deconvolutional variant for images.

#include <string>

#include "base/input_error.h"

namespace ilpo::nets {

enum class NetKind { Mlp, Conv };

inline const char* to_string(NetKind kind) {
  return kind == NetKind::Mlp ? "mlp" : "conv";
}

/// "mlp" or "conv"; throws ilpo::InputError naming both for anything else.
inline NetKind parse_net_kind(const std::string& name) {
  if (name == "mlp") return NetKind::Mlp;
  if (name == "conv") return NetKind::Conv;
  throw InputError("network kind '" + name + "': expected mlp or conv");
}

}  // namespace ilpo::nets

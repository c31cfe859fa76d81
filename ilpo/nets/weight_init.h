#pragma once
/// How a network's weights start: LibTorch's default (Kaiming-uniform weights, uniform biases in
/// ±1/sqrt(fan_in)), or the authors' code's (ashedwards/ILPO): its fully connected layers are
/// TF-Slim's, Glorot (Xavier) uniform weights and zero biases, and its conv and deconv filters
/// are drawn from N(0, 0.02) without biases (here: biases at zero).

#include <string>

#include "base/input_error.h"

namespace torch::nn {
class Module;
}

namespace ilpo::nets {

enum class WeightInit { Default, Authors };

inline const char* to_string(WeightInit init) {
  return init == WeightInit::Default ? "default" : "authors";
}

/// "default" or "authors"; throws ilpo::InputError otherwise.
inline WeightInit parse_weight_init(const std::string& name) {
  if (name == "default") return WeightInit::Default;
  if (name == "authors") return WeightInit::Authors;
  throw InputError("init '" + name + "': expected default or authors");
}

/// Re-draws every Linear, Conv2d and ConvTranspose2d layer under `root` with `init`, from
/// LibTorch's generator; Default leaves the module as constructed. A layer stored as column
/// blocks (the MLP generator's first layer) is drawn as the one layer it is.
void initialize_weights(torch::nn::Module& root, WeightInit init);

/// A network as every trainer builds one: constructed from `options` (LibTorch's generator
/// draws its default weights), re-drawn with `init`, then moved to `device`. The draws happen in
/// that order, so a seeded generator gives the same network wherever it is built.
template <typename ModuleHolder, typename Options, typename Device>
ModuleHolder make_network(const Options& options, WeightInit init, const Device& device) {
  ModuleHolder network(options);
  initialize_weights(*network, init);
  network->to(device);
  return network;
}

}  // namespace ilpo::nets

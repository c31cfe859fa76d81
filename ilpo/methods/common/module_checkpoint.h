#pragma once
/// Writes named modules into one LibTorch archive, through a temporary file renamed into place so
/// that a crash never leaves a half-written checkpoint under the final name.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <torch/nn/module.h>

namespace ilpo::methods {

using NamedModules = std::vector<std::pair<std::string, std::shared_ptr<torch::nn::Module>>>;

/// Each module is stored as a sub-archive under its name (torch::serialize::InputArchive's
/// read_archive gets it back). Throws ilpo::InputError when the file cannot be written.
void save_modules(const std::string& path, const NamedModules& modules);

}  // namespace ilpo::methods

#pragma once
/// What built this binary: the project's version and the LibTorch it links, recorded in every
/// results directory and dataset.

#include <string>

namespace ilpo {

std::string project_version();  ///< e.g. "0.1.0"
std::string torch_version();    ///< e.g. "1.13.1"

}  // namespace ilpo

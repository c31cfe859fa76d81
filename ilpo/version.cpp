#include "ilpo/version.h"

#include <torch/version.h>

namespace ilpo {

std::string project_version() {
  return ILPO_PROJECT_VERSION;
}
std::string torch_version() {
  return TORCH_VERSION;
}

}  // namespace ilpo

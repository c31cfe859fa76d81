#include "ilpo/common/device.h"

#include <torch/cuda.h>

#include "base/input_error.h"

namespace ilpo::common {

c10::Device parse_device(const std::string& name) {
  if (name == "cpu") return c10::Device(c10::kCPU);
  if (name == "cuda" || name.rfind("cuda:", 0) == 0) {
    int index = 0;
    if (name.size() > 5) {
      const std::string digits = name.substr(5);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
        throw InputError("device '" + name + "': expected cpu, cuda or cuda:N");
      index = std::stoi(digits);
    }
    const int available = static_cast<int>(torch::cuda::device_count());
    if (!torch::cuda::is_available() || index >= available)
      throw InputError("device '" + name + "': this LibTorch sees " + std::to_string(available) +
                       " CUDA device(s)");
    return c10::Device(c10::kCUDA, static_cast<c10::DeviceIndex>(index));
  }
  throw InputError("device '" + name + "': expected cpu, cuda or cuda:N");
}

c10::Device resolve_device(const std::string& name) {
  if (name == "auto")
    return torch::cuda::is_available() ? c10::Device(c10::kCUDA, 0) : c10::Device(c10::kCPU);
  return parse_device(name);
}

}  // namespace ilpo::common

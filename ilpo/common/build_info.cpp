#include "ilpo/common/build_info.h"

#include <dlfcn.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <vector>

#include <torch/cuda.h>

namespace ilpo::common {

std::string blas_description() {
  void* symbol = dlsym(RTLD_DEFAULT, "sgemm_");
  Dl_info info{};
  if (!symbol || !dladdr(symbol, &info) || !info.dli_fname) return "unknown";
  std::error_code ec;
  const auto resolved = std::filesystem::canonical(info.dli_fname, ec);
  std::string text = ec ? info.dli_fname : resolved.string();
  // Looked up at run time, like the BLAS itself: any BLAS links.
  using GetConfig = char* (*)();
  if (auto config = reinterpret_cast<GetConfig>(dlsym(RTLD_DEFAULT, "openblas_get_config")))
    text += std::string(" (") + config() + ")";
  return text;
}

std::string gpu_name(int index) {
  // One folder per GPU named by its PCI address; their order is the driver's, which is CUDA's
  // default (PCI bus) order unless CUDA_VISIBLE_DEVICES or CUDA_DEVICE_ORDER reorders them.
  std::vector<std::filesystem::path> gpus;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/proc/driver/nvidia/gpus", ec))
    gpus.push_back(entry.path());
  std::sort(gpus.begin(), gpus.end());
  if (index < 0 || static_cast<size_t>(index) >= gpus.size() || std::getenv("CUDA_VISIBLE_DEVICES"))
    return "";
  std::ifstream in(gpus[static_cast<size_t>(index)] / "information");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("Model:", 0) == 0) {
      const size_t start = line.find_first_not_of(" \t", 6);
      return start == std::string::npos ? "" : line.substr(start);
    }
  return "";
}

std::string cuda_description() {
  if (!torch::cuda::is_available()) return "none";
  const int count = static_cast<int>(torch::cuda::device_count());
  std::string text = std::to_string(count) + " device(s)";
  using RuntimeVersion = int (*)(int*);
  int version = 0;
  if (auto get = reinterpret_cast<RuntimeVersion>(dlsym(RTLD_DEFAULT, "cudaRuntimeGetVersion"));
      get && get(&version) == 0)
    text += ", CUDA runtime " + std::to_string(version / 1000) + "." +
            std::to_string(version % 1000 / 10);
  for (int i = 0; i < count; ++i)
    if (const std::string name = gpu_name(i); !name.empty())
      text += ", cuda:" + std::to_string(i) + " " + name;
  return text;
}

}  // namespace ilpo::common

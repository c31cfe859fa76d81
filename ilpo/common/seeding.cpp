#include "ilpo/common/seeding.h"

#include <string>

#include <dlfcn.h>

#include <torch/torch.h>

#include "base/input_error.h"

namespace ilpo::common {

void seed_torch(uint64_t seed) {
  torch::manual_seed(seed);
}

void set_torch_threads(int threads) {
  if (threads < 1) throw InputError("threads must be at least 1, got " + std::to_string(threads));
  if (torch::get_num_threads() != threads) torch::set_num_threads(threads);
  // LibTorch's setting does not reach OpenBLAS, whose own pool would otherwise split even
  // 32-row products across busy cores (2x slower per step here). Looked up at run time so that
  // any BLAS links.
  using SetThreads = void (*)(int);
  if (auto set_blas = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
    set_blas(threads);
}

}  // namespace ilpo::common

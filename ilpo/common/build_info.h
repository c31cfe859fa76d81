#pragma once
/// What this binary runs on, beyond its version (ilpo/version.h): the BLAS library LibTorch's
/// products go through, and the CUDA devices this LibTorch sees. For `ilpo --version`, run.json
/// and `ilpo bench`.

#include <string>

namespace ilpo::common {

/// The BLAS shared library that provides sgemm_, with Debian's alternatives symlinks resolved
/// (e.g. ".../openblas-pthread/libblas.so.3"), and OpenBLAS's own build line when it is
/// OpenBLAS; "unknown" when no sgemm_ is loaded.
std::string blas_description();

/// "none" when this LibTorch has no usable CUDA device; otherwise the device count, the CUDA
/// runtime version and each GPU's model name where the driver tells them.
std::string cuda_description();

/// The GPU model of CUDA device `index` from the NVIDIA driver (/proc/driver/nvidia), or ""
/// when it is not known.
std::string gpu_name(int index);

}  // namespace ilpo::common

#pragma once
/// Seeding and threading of LibTorch's process-wide state, in one place.

#include <cstdint>

namespace ilpo::common {

/// Seeds LibTorch's global generators (CPU, and CUDA when present). Weight initialisation draws
/// from them, so seed before constructing networks.
void seed_torch(uint64_t seed);

/// Sets LibTorch's intra-op thread count and, when the BLAS is OpenBLAS, its thread count too
/// (both process-wide). One thread is the fastest setting for ILPO's small networks on a shared
/// two-core machine. Throws ilpo::InputError for threads < 1.
void set_torch_threads(int threads);

}  // namespace ilpo::common

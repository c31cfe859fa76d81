#pragma once
/// Device selection by name, so that option structs can carry a plain string.

#include <string>

#include <c10/core/Device.h>

namespace ilpo::common {

/// Parses "cpu", "cuda" or "cuda:N". Throws ilpo::InputError for any other name, and for a CUDA
/// device when this LibTorch build has no CUDA or fewer devices than asked for.
c10::Device parse_device(const std::string& name);

/// Like parse_device, and also accepts "auto": the first CUDA device when one is usable, else
/// the CPU.
c10::Device resolve_device(const std::string& name);

}  // namespace ilpo::common

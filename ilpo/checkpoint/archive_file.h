#pragma once
/// Writing a LibTorch archive so that a reader never sees half a file: it is saved under a
/// temporary name next to the target and renamed into place when complete.

#include <string>

#include <torch/torch.h>

namespace ilpo::checkpoint {

/// Saves `archive` to `path`, creating its parent directories. Throws ilpo::InputError naming
/// `path` when it cannot be written or moved into place; the temporary file is removed then.
void save_archive_atomically(torch::serialize::OutputArchive& archive, const std::string& path);

}  // namespace ilpo::checkpoint

#pragma once
/// LibTorch archives as files that can be trusted: written whole or not at all, and read back
/// only when every byte is the one that was written (zip_integrity.h says how and why).

#include <string>

#include <torch/torch.h>

namespace ilpo::checkpoint {

/// Saves `archive` to `path`, creating its parent directories. The archive is serialised in
/// memory and written through a temporary file renamed into place, so neither a crash nor a full
/// disk leaves half a file under `path`; throws ilpo::InputError naming `path` when it cannot be
/// written (the temporary file is removed then).
void save_archive_atomically(torch::serialize::OutputArchive& archive, const std::string& path);

/// Opens the archive at `path` after checking every byte of it (check_zip_integrity) and that
/// each tensor's declared storage has a data record of its size. Throws ilpo::InputError naming
/// `path`, and the entry where there is one, when the file is missing, not a regular file, or
/// damaged in any way.
torch::serialize::InputArchive load_archive_file(const std::string& path);

/// Called in a catch block while reading `path`: rethrows ilpo::InputError as it is and any other
/// error (LibTorch's, TorchScript's parser's, an allocation a damaged size asked for) as an
/// ilpo::InputError that names `path` in one line, so that a damaged file exits with status 2.
[[noreturn]] void rethrow_as_damaged(const std::string& path, const std::string& what);

/// Throws ilpo::InputError naming `path` and `key` unless `tensor`'s storage holds every element
/// its sizes, strides and offset address.
void check_tensor(const torch::Tensor& tensor, const std::string& path, const std::string& key);

}  // namespace ilpo::checkpoint

#pragma once
/// Checking a LibTorch archive (a zip file) byte for byte before LibTorch parses it.
///
/// LibTorch's zip reader skips the CRC-32 that every entry carries, and its TorchScript parser
/// can crash on a damaged code entry; a tensor's storage is sized by what the pickle declares,
/// whatever its data record holds. So a checkpoint is read into memory, its zip structure and
/// every entry's CRC-32 are checked here, and only then is it handed to LibTorch. No LibTorch
/// in this file.

#include <cstdint>
#include <string>
#include <vector>

namespace ilpo::checkpoint {

struct ZipRecord {
  std::string name;   ///< as in the zip, e.g. "archive/data/0"
  uint64_t size = 0;  ///< uncompressed bytes
};

/// The records of the zip `bytes`, after checking that its end-of-central-directory, central
/// directory and local headers agree and lie inside the file, and that every record's contents
/// (inflated where deflated) match their CRC-32. Throws ilpo::InputError naming `path` and the
/// record otherwise.
std::vector<ZipRecord> check_zip_integrity(const std::string& bytes, const std::string& path);

}  // namespace ilpo::checkpoint

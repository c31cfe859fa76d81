#include "ilpo/checkpoint/archive_file.h"

#include <unistd.h>

#include <filesystem>
#include <system_error>

#include "envs/input_error.h"

namespace ilpo::checkpoint {

void save_archive_atomically(torch::serialize::OutputArchive& archive, const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  // The pid keeps two processes saving the same checkpoint from writing one temporary file.
  const fs::path temp = target.string() + ".tmp-" + std::to_string(::getpid());
  try {
    archive.save_to(temp.string());
  } catch (const c10::Error& e) {
    fs::remove(temp, ec);
    throw InputError(path + ": cannot write checkpoint: " + e.what_without_backtrace());
  }
  fs::rename(temp, target, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw InputError(path + ": cannot move checkpoint into place: " + ec.message());
  }
}

}  // namespace ilpo::checkpoint

#include "ilpo/checkpoint/checkpoint_path.h"

#include <filesystem>

#include "base/input_error.h"
#include "base/missing_file_error.h"

namespace ilpo::checkpoint {

std::string checkpoint_path(const std::string& given, const std::string& file_in_seed_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;  // a symbolic link loop is an error code, not an exception
  const std::string path =
      fs::is_directory(given, ec) ? (fs::path(given) / file_in_seed_dir).string() : given;
  if (!fs::is_regular_file(path, ec)) {
    if (ec && ec != std::errc::no_such_file_or_directory)
      throw InputError(path + ": " + ec.message());
    throw MissingFileError(path + ": no such checkpoint file");
  }
  return path;
}

}  // namespace ilpo::checkpoint

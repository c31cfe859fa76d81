#include "experiments/cli/checkpoint_path.h"

#include <filesystem>

#include "base/input_error.h"

namespace ilpo::cli {

std::string checkpoint_path(const std::string& given, const std::string& file_in_seed_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;  // a symbolic link loop is an error code, not an exception
  const std::string path =
      fs::is_directory(given, ec) ? (fs::path(given) / file_in_seed_dir).string() : given;
  if (!fs::is_regular_file(path, ec))
    throw InputError(path + ": " +
                     (ec && ec != std::errc::no_such_file_or_directory
                          ? ec.message()
                          : "no such checkpoint file"));
  return path;
}

}  // namespace ilpo::cli

#include "experiments/runner/demo_cache.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>

#include <spdlog/spdlog.h>

#include "envs/input_error.h"
#include "ilpo/data/collect.h"

namespace ilpo::runner {

namespace {
/// Holds flock() on a file for its lifetime.
class FileLock {
 public:
  explicit FileLock(const std::string& path) {
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT, 0644);
    if (fd_ < 0) throw InputError(path + ": cannot create lock file");
    ::flock(fd_, LOCK_EX);
  }
  ~FileLock() {
    ::flock(fd_, LOCK_UN);
    ::close(fd_);
  }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_ = -1;
};

std::string format_number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}
}  // namespace

std::string demo_cache_name(const config::EnvConfig& env, const config::DemoConfig& demos) {
  std::string name = env.name;
  for (const auto& [key, value] : env.params) name += "-" + key + "=" + value;
  name += "-" + demos.expert + "-steps" + std::to_string(demos.steps) + "-noise" +
          format_number(demos.noise) + "-seed" + std::to_string(demos.seed);
  for (char& c : name)
    if (c == '/' || c == ' ') c = '_';
  return name;
}

std::string resolve_demonstrations(const config::ExperimentConfig& config) {
  namespace fs = std::filesystem;
  if (!config.demos.path.empty()) {
    if (!fs::is_directory(config.demos.path))
      throw InputError("demos.path '" + config.demos.path + "': no such dataset directory");
    return config.demos.path;
  }
  std::error_code ec;
  fs::create_directories(config.demos.cache_dir, ec);
  if (ec) throw InputError("demos.cache_dir '" + config.demos.cache_dir + "': " + ec.message());
  const std::string dir =
      (fs::path(config.demos.cache_dir) / demo_cache_name(config.env, config.demos)).string();
  FileLock lock(dir + ".lock");
  // The writer renames a complete dataset into place, so a directory that exists is complete.
  if (fs::is_directory(dir)) return dir;
  spdlog::info("generating demonstrations: {} ({} steps, noise {})", dir, config.demos.steps,
               config.demos.noise);
  data::CollectOptions options;
  options.steps = config.demos.steps;
  options.noise = config.demos.noise;
  options.seed = config.demos.seed;
  const auto summary = data::collect_demonstrations(
      config.env.name, config.env.params, config.demos.expert, options, dir, /*overwrite=*/false);
  spdlog::info(
      "demonstrations: {} episodes, {} steps, mean return {:.1f}, clean expert return {:.1f}",
      summary.episodes, summary.steps, summary.mean_return, summary.clean_return);
  return dir;
}

}  // namespace ilpo::runner

#include "experiments/runner/demo_cache.h"

#include <cerrno>
#include <filesystem>
#include <sstream>

#include <signal.h>
#include <sys/types.h>

#include <spdlog/spdlog.h>

#include "base/input_error.h"
#include "envs/registry.h"
#include "experiments/runner/interrupt.h"
#include "experiments/runner/run_record.h"
#include "ilpo/data/collect.h"
#include "ilpo/data/file_lock.h"

namespace ilpo::runner {

namespace {
std::string format_number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}
/// Removes what killed generations of `dir` left (DIR.partial-PID, tens of MB each). Called with
/// DIR's lock held, which every generation into the cache holds while it writes; the PID must
/// also be gone, since a process on another host of a shared cache may reuse none of ours.
void remove_stale_partials(const std::string& dir) {
  namespace fs = std::filesystem;
  const fs::path target(dir);
  const std::string prefix = target.filename().string() + ".partial-";
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(target.parent_path(), ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.empty() || digits.size() > 9 ||
        digits.find_first_not_of("0123456789") != std::string::npos)
      continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    if (::kill(pid, 0) == 0 || errno != ESRCH) continue;  // alive (or not ours to judge)
    std::error_code remove_ec;
    const auto removed = fs::remove_all(entry.path(), remove_ec);
    if (remove_ec)
      spdlog::warn("{}: cannot remove what a killed generation left: {}", entry.path().string(),
                   remove_ec.message());
    else
      spdlog::info("removed {} ({} files) that a killed generation (pid {}) left",
                   entry.path().string(), removed, pid);
  }
}

}  // namespace

std::string demo_cache_name(const config::EnvConfig& env, const config::DemoConfig& demos) {
  std::string name = env.name;
  for (const auto& [key, value] : env.params) name += "-" + key + "=" + value;
  name += "-" + demos.expert + "-steps" + std::to_string(demos.steps) + "-noise" +
          format_number(demos.noise) + "-seed" + std::to_string(demos.seed);
  // Datasets recorded before the env's observations last changed are not reused.
  const int revision = envs::make_env(env.name, env.params)->spec().observation_revision;
  if (revision > 0) name += "-obs" + std::to_string(revision);
  for (char& c : name)
    if (c == '/' || c == ' ') c = '_';
  return name;
}

std::string resolve_demonstrations(const config::ExperimentConfig& config) {
  namespace fs = std::filesystem;
  if (!config.demos.path.empty()) {
    std::error_code ec;  // a symbolic link loop is an error code, not an exception
    if (!fs::is_directory(config.demos.path, ec))
      throw InputError("demos.path '" + config.demos.path + "': " +
                       (ec && ec != std::errc::no_such_file_or_directory
                            ? ec.message()
                            : "no such dataset directory"));
    return config.demos.path;
  }
  std::error_code ec;
  fs::create_directories(config.demos.cache_dir, ec);
  if (ec) throw InputError("demos.cache_dir '" + config.demos.cache_dir + "': " + ec.message());
  const std::string dir =
      (fs::path(config.demos.cache_dir) / demo_cache_name(config.env, config.demos)).string();
  const data::FileLock lock = data::FileLock::acquire(dir + ".lock");
  remove_stale_partials(dir);
  // The writer renames a complete dataset into place, so a directory that exists is complete.
  if (fs::is_directory(dir)) return dir;
  spdlog::info("generating demonstrations: {} ({} steps, noise {})", dir, config.demos.steps,
               config.demos.noise);
  data::CollectOptions options;
  options.steps = config.demos.steps;
  options.noise = config.demos.noise;
  options.seed = config.demos.seed;
  options.code_permalink = default_code_permalink();
  const auto summary = data::collect_demonstrations(
      config.env.name, config.env.params, config.demos.expert, options, dir, /*overwrite=*/false,
      // Between episodes; an interrupted generation removes its partial directory.
      [](int64_t, int64_t) { throw_if_interrupted(); });
  spdlog::info(
      "demonstrations: {} episodes, {} steps, mean return {:.1f}, clean expert return {:.1f}",
      summary.episodes, summary.steps, summary.mean_return, summary.clean_return);
  return dir;
}

}  // namespace ilpo::runner

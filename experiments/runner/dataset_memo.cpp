#include "experiments/runner/dataset_memo.h"

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <tuple>
#include <vector>

#include "experiments/runner/run_record.h"

namespace ilpo::runner {
namespace {

namespace fs = std::filesystem;

/// What identifies a dataset's files' contents cheaply: each file's size and mtime.
using Fingerprint = std::vector<std::tuple<uintmax_t, fs::file_time_type::rep>>;

Fingerprint fingerprint(const std::string& dataset_dir) {
  Fingerprint f;
  for (const char* name : {"metadata.json", "main_data.hdf5"}) {
    const fs::path path = fs::path(dataset_dir) / "data" / name;
    std::error_code size_error, time_error;
    const uintmax_t size = fs::file_size(path, size_error);
    const auto time = fs::last_write_time(path, time_error);
    if (size_error || time_error) return {};  // missing: never matches, the load reports it
    f.emplace_back(size, time.time_since_epoch().count());
  }
  return f;
}

struct Entry {
  Fingerprint fingerprint;
  std::shared_ptr<const data::DemoDataset> dataset;
  std::optional<std::string> checksum;
};

std::mutex g_mutex;
std::map<std::string, Entry>& entries() {
  static std::map<std::string, Entry> memo;
  return memo;
}

/// The entry of `dataset_dir`, emptied first when its files changed since it was filled.
Entry& current_entry(const std::string& dataset_dir) {
  const Fingerprint now = fingerprint(dataset_dir);
  fs::path key = fs::absolute(dataset_dir).lexically_normal();
  if (key.filename().empty()) key = key.parent_path();  // "DIR/" and "DIR" are one dataset
  Entry& e = entries()[key.string()];
  if (now.empty() || e.fingerprint != now) e = Entry{now, nullptr, std::nullopt};
  return e;
}

}  // namespace

std::shared_ptr<const data::DemoDataset> memoized_dataset(const std::string& dataset_dir) {
  std::lock_guard<std::mutex> lock(g_mutex);
  Entry& e = current_entry(dataset_dir);
  if (!e.dataset)
    e.dataset = std::make_shared<const data::DemoDataset>(data::DemoDataset::load(dataset_dir));
  return e.dataset;
}

std::string memoized_checksum(const std::string& dataset_dir) {
  std::lock_guard<std::mutex> lock(g_mutex);
  Entry& e = current_entry(dataset_dir);
  if (!e.checksum) e.checksum = dataset_checksum(dataset_dir);
  return *e.checksum;
}

}  // namespace ilpo::runner

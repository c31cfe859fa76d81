#include "experiments/runner/run_record.h"

#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/input_error.h"
#include "ilpo/common/build_info.h"
#include "ilpo/common/device.h"
#include "ilpo/version.h"

namespace ilpo::runner {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr uint64_t kFnvOffset = 14695981039346656037ull;
constexpr uint64_t kFnvPrime = 1099511628211ull;

void fnv_mix(uint64_t& hash, uint64_t word) {
  hash ^= word;
  hash *= kFnvPrime;
}

void fnv_mix_bytes(uint64_t& hash, const unsigned char* bytes, size_t n) {
  for (size_t i = 0; i < n; i += 8) {
    uint64_t word = 0;
    for (size_t b = 0; b < 8 && i + b < n; ++b)
      word |= static_cast<uint64_t>(bytes[i + b]) << (8 * b);
    fnv_mix(hash, word);
  }
}

void hash_file(uint64_t& hash, const fs::path& path, const std::string& name) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot read for the dataset checksum");
  fnv_mix_bytes(hash, reinterpret_cast<const unsigned char*>(name.data()), name.size());
  std::error_code ec;
  const uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputError(path.string() + ": " + ec.message());
  fnv_mix(hash, static_cast<uint64_t>(size));
  std::vector<char> buffer(1 << 20);  // a multiple of 8: words never straddle two reads
  uintmax_t total = 0;
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto n = static_cast<size_t>(in.gcount());
    fnv_mix_bytes(hash, reinterpret_cast<const unsigned char*>(buffer.data()), n);
    total += n;
  }
  if (in.bad() || total != size)
    throw InputError(path.string() + ": read failed while computing the dataset checksum");
}

std::string trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  size_t start = 0;
  while (start < s.size() && std::isspace(static_cast<unsigned char>(s[start]))) ++start;
  return s.substr(start);
}

std::string read_small_file(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return "";
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string env_or_empty(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return trim(line.substr(colon + 1));
    }
  return "unknown";
}

std::string hostname() {
  char buffer[256] = {};
  if (::gethostname(buffer, sizeof buffer - 1) != 0) return "unknown";
  return buffer;
}

/// The commit a ref names: the loose ref file, else packed-refs.
std::string resolve_ref(const fs::path& git_dir, const std::string& ref) {
  const std::string loose = trim(read_small_file(git_dir / ref));
  if (!loose.empty()) return loose;
  std::ifstream packed(git_dir / "packed-refs");
  for (std::string line; std::getline(packed, line);) {
    const auto space = line.find(' ');
    if (space != std::string::npos && line.substr(space + 1) == ref) return line.substr(0, space);
  }
  return "";
}

bool looks_like_commit(const std::string& s) {
  if (s.size() != 40) return false;
  for (char c : s)
    if (!std::isxdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

}  // namespace

std::string source_git_commit() {
  // __FILE__ is the absolute path CMake compiles with: SOURCE/experiments/runner/run_record.cpp.
  const fs::path source_root = fs::path(__FILE__).parent_path().parent_path().parent_path();
  fs::path git = source_root / ".git";
  std::error_code ec;
  if (fs::is_regular_file(git, ec)) {  // a worktree or submodule: "gitdir: PATH"
    const std::string text = trim(read_small_file(git));
    if (text.rfind("gitdir:", 0) != 0) return "unknown";
    fs::path target = trim(text.substr(7));
    git = target.is_absolute() ? target : source_root / target;
  }
  const std::string head = trim(read_small_file(git / "HEAD"));
  std::string commit = head;
  if (head.rfind("ref:", 0) == 0) {
    const std::string ref = trim(head.substr(4));
    commit = resolve_ref(git, ref);
    // A worktree keeps its branch refs in the common directory.
    if (commit.empty()) {
      const std::string common = trim(read_small_file(git / "commondir"));
      if (!common.empty())
        commit = resolve_ref(fs::path(common).is_absolute() ? fs::path(common) : git / common, ref);
    }
  }
  return looks_like_commit(commit) ? commit : "unknown";
}

std::string default_code_permalink() {
  return "ilpo " + project_version() + ", git commit " + source_git_commit();
}

void describe_build_and_host(RunRecord& record, const std::string& device_name) {
  record.project_version = project_version();
  record.torch_version = torch_version();
  record.blas = common::blas_description();
  const c10::Device device = common::resolve_device(device_name);
  record.device = device.str();
  record.gpu = device.is_cuda() ? common::gpu_name(device.index()) : "";
  record.cuda = common::cuda_description();
  record.git_commit = source_git_commit();
  record.hostname = hostname();
  record.cpu_model = cpu_model();
  record.omp_threads = env_or_empty("OMP_NUM_THREADS");
  record.openblas_threads = env_or_empty("OPENBLAS_NUM_THREADS");
}

std::string utc_now_iso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buffer;
}

std::string dataset_checksum(const std::string& dataset_dir) {
  uint64_t hash = kFnvOffset;
  for (const char* name : {"metadata.json", "main_data.hdf5"})
    hash_file(hash, fs::path(dataset_dir) / "data" / name, name);
  char text[32];
  std::snprintf(text, sizeof text, "fnv1a64w:%016llx", static_cast<unsigned long long>(hash));
  return text;
}

std::string to_json(const RunRecord& r) {
  json j;
  j["status"] = r.status;
  if (!r.reason.empty()) j["reason"] = r.reason;
  j["config"] = {
      {"resolved", r.config_path}, {"source", r.source_config_path}, {"overrides", r.overrides}};
  j["build"] = {{"project_version", r.project_version},
                {"git_commit", r.git_commit},
                {"torch_version", r.torch_version},
                {"blas", r.blas}};
  if (!r.dataset_path.empty())
    j["dataset"] = {
        {"id", r.dataset_id}, {"path", r.dataset_path}, {"checksum", r.dataset_checksum}};
  j["seeds"] = r.seeds;
  j["finished_seeds"] = r.finished_seeds;
  j["step1_saved_seeds"] = r.step1_saved_seeds;
  j["host"] = {{"hostname", r.hostname},
               {"cpu_model", r.cpu_model},
               {"threads", r.threads},
               {"OMP_NUM_THREADS", r.omp_threads},
               {"OPENBLAS_NUM_THREADS", r.openblas_threads},
               {"device", r.device},
               {"gpu", r.gpu},
               {"cuda", r.cuda}};
  j["started"] = r.started;
  if (!r.ended.empty()) j["ended"] = r.ended;
  if (!r.phase_seconds.empty()) j["phase_seconds"] = r.phase_seconds;
  // error_handler replace: a reason quoting a corrupt file's bytes must not make the dump throw.
  return j.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

std::optional<RunRecord> read_run_record(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  const json j = json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object()) return std::nullopt;
  try {
    RunRecord r;
    r.status = j.at("status").get<std::string>();
    r.reason = j.value("reason", "");
    const json& config = j.at("config");
    r.config_path = config.at("resolved").get<std::string>();
    r.source_config_path = config.at("source").get<std::string>();
    r.overrides = config.at("overrides").get<std::vector<std::string>>();
    const json& build = j.at("build");
    r.project_version = build.at("project_version").get<std::string>();
    r.git_commit = build.at("git_commit").get<std::string>();
    r.torch_version = build.at("torch_version").get<std::string>();
    if (j.contains("dataset")) {
      const json& d = j.at("dataset");
      r.dataset_id = d.at("id").get<std::string>();
      r.dataset_path = d.at("path").get<std::string>();
      r.dataset_checksum = d.at("checksum").get<std::string>();
    }
    r.seeds = j.at("seeds").get<std::vector<uint64_t>>();
    r.finished_seeds = j.at("finished_seeds").get<std::vector<uint64_t>>();
    r.step1_saved_seeds = j.at("step1_saved_seeds").get<std::vector<uint64_t>>();
    const json& host = j.at("host");
    r.hostname = host.at("hostname").get<std::string>();
    r.cpu_model = host.at("cpu_model").get<std::string>();
    r.threads = host.at("threads").get<int>();
    r.omp_threads = host.at("OMP_NUM_THREADS").get<std::string>();
    r.openblas_threads = host.at("OPENBLAS_NUM_THREADS").get<std::string>();
    // Absent from records written before they were recorded.
    r.blas = build.value("blas", "");
    r.device = host.value("device", "");
    r.gpu = host.value("gpu", "");
    r.cuda = host.value("cuda", "");
    r.started = j.at("started").get<std::string>();
    r.ended = j.value("ended", "");
    if (j.contains("phase_seconds"))
      r.phase_seconds = j.at("phase_seconds").get<std::map<std::string, double>>();
    return r;
  } catch (const json::exception&) {
    return std::nullopt;
  }
}

}  // namespace ilpo::runner

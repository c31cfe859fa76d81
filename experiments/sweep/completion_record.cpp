#include "experiments/sweep/completion_record.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "base/atomic_file.h"

namespace ilpo::sweep {

std::optional<CompletionRecord> read_completion_record(const std::string& run_dir) {
  std::ifstream in(std::filesystem::path(run_dir) / kRecordFile);
  if (!in) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    CompletionRecord r;
    r.id = j.at("id").get<std::string>();
    r.index = j.at("index").get<size_t>();
    r.status = j.at("status").get<std::string>();
    r.exit_code = j.at("exit_code").get<int>();
    r.signal = j.value("signal", 0);
    r.started = j.value("started", "");
    r.ended = j.value("ended", "");
    r.seconds = j.value("seconds", 0.0);
    r.error = j.value("error", "");
    return r;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;  // unreadable: treated as unfinished, so the run is redone
  }
}

void write_completion_record(const std::string& run_dir, const CompletionRecord& r) {
  nlohmann::json j;
  j["id"] = r.id;
  j["index"] = r.index;
  j["status"] = r.status;
  j["exit_code"] = r.exit_code;
  j["signal"] = r.signal;
  j["started"] = r.started;
  j["ended"] = r.ended;
  j["seconds"] = r.seconds;
  j["error"] = r.error;
  ilpo::write_file_atomically((std::filesystem::path(run_dir) / kRecordFile).string(),
                              j.dump(2) + "\n");
}

std::string last_error_line(const std::string& log_path) {
  std::ifstream in(log_path);
  std::string last_error, last_line;
  for (std::string line; std::getline(in, line);) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    last_line = line;
    std::string lower = line;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (lower.find("error") != std::string::npos) last_error = line;
  }
  std::string line = last_error.empty() ? last_line : last_error;
  if (line.size() > 400) line = line.substr(0, 400) + "...";
  return line;
}

std::string utc_now() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto millis =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm utc{};
  ::gmtime_r(&seconds, &utc);
  char buffer[40];
  const size_t n = std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%S", &utc);
  std::snprintf(buffer + n, sizeof buffer - n, ".%03dZ", static_cast<int>(millis));
  return buffer;
}

}  // namespace ilpo::sweep

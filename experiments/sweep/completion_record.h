#pragma once
/// The completion record of one sweep run, `runs/<id>/sweep_run.json` (not the run's own
/// run.json, runner::RunRecord), written atomically by the sweep after the run's process exits.
/// A run is finished exactly when its record says "ok": the record is written only after the
/// process has exited 0, so a run killed midway never has one and its partial results are never
/// merged.

#include <optional>
#include <string>

namespace ilpo::sweep {

struct CompletionRecord {
  std::string id;
  size_t index = 0;
  std::string status;  ///< "ok" or "failed"
  int exit_code = -1;  ///< -1 when the process was killed by a signal
  int signal = 0;
  std::string started;  ///< UTC, ISO 8601
  std::string ended;
  double seconds = 0.0;
  std::string error;  ///< for failures: the last error line of the run's log

  bool ok() const { return status == "ok"; }
};

/// The record in `run_dir`, or nullopt when there is none (or it cannot be read).
std::optional<CompletionRecord> read_completion_record(const std::string& run_dir);
void write_completion_record(const std::string& run_dir, const CompletionRecord& record);

/// The last line of `log_path` that mentions an error, else its last non-empty line.
std::string last_error_line(const std::string& log_path);

/// Now, as UTC ISO 8601 with milliseconds.
std::string utc_now();

inline constexpr const char* kRecordFile = "sweep_run.json";
inline constexpr const char* kLogFile = "log.txt";
inline constexpr const char* kLockFile = "running.lock";
inline constexpr const char* kRunConfigFile = "sweep_config.yaml";

}  // namespace ilpo::sweep

#include "experiments/sweep/sweep_status.h"

#include <filesystem>
#include <map>
#include <sstream>

#include "base/input_error.h"
#include "experiments/sweep/completion_record.h"
#include "experiments/sweep/sweep_merge.h"
#include "ilpo/data/file_lock.h"

namespace ilpo::sweep {

namespace fs = std::filesystem;

const char* to_string(RunState state) {
  switch (state) {
    case RunState::Finished:
      return "finished";
    case RunState::Running:
      return "running";
    case RunState::Failed:
      return "failed";
    case RunState::Interrupted:
      return "interrupted";
    case RunState::NotStarted:
      return "not started";
  }
  return "?";
}

SweepStatus read_status(const std::string& out_dir) {
  const fs::path yaml = fs::path(out_dir) / "sweep.yaml";
  if (!fs::exists(yaml))
    throw InputError(yaml.string() + ": not found; is '" + out_dir +
                     "' a sweep's --out directory?");
  SweepStatus status{load_sweep(yaml.string(), {}), {}};
  for (const auto& run : status.sweep.runs) {
    const fs::path dir = fs::path(out_dir) / "runs" / run.id;
    RunStatus s;
    s.run = &run;
    const auto record = read_completion_record(dir.string());
    if (data::FileLock::is_held_elsewhere((dir / kLockFile).string())) {
      s.state = RunState::Running;
    } else if (record) {
      s.state = record->ok() ? RunState::Finished : RunState::Failed;
      s.error = record->error;
      if (record->ok()) {
        // Finished once, but what it left cannot be merged: the next sweep runs it again.
        const std::string damage = damaged_results(dir.string());
        if (!damage.empty()) {
          s.state = RunState::Failed;
          s.error = "results damaged: " + damage;
        }
      }
    } else {
      s.state = fs::exists(dir) ? RunState::Interrupted : RunState::NotStarted;
    }
    status.runs.push_back(s);
  }
  return status;
}

std::string describe(const SweepStatus& status, const std::string& out_dir) {
  std::map<RunState, size_t> counts;
  for (const auto& s : status.runs) ++counts[s.state];
  std::ostringstream out;
  out << "sweep " << out_dir << ": " << status.runs.size() << " runs: ";
  const RunState order[] = {RunState::Finished, RunState::Running, RunState::Failed,
                            RunState::Interrupted, RunState::NotStarted};
  for (size_t i = 0; i < 5; ++i)
    out << (i ? ", " : "") << counts[order[i]] << " " << to_string(order[i]);
  out << "\n";
  for (const auto& s : status.runs) {
    if (s.state == RunState::Finished || s.state == RunState::NotStarted) continue;
    out << "  " << to_string(s.state) << ": " << s.run->id;
    if (s.state == RunState::Failed) out << ": " << s.error;
    out << "\n";
  }
  if (counts[RunState::Interrupted] + counts[RunState::Failed] + counts[RunState::NotStarted] > 0)
    out << "rerun the same ilpo sweep command (or `ilpo sweep " << out_dir << "/sweep.yaml --out "
        << out_dir << "`) to run the rest\n";
  return out.str();
}

}  // namespace ilpo::sweep

#pragma once
/// Where a sweep directory stands, from its sweep.yaml (the full run list), each run's
/// completion record and whether a live process holds the run's lock.

#include <string>
#include <vector>

#include "experiments/sweep/sweep_spec.h"

namespace ilpo::sweep {

enum class RunState {
  Finished,     ///< record says ok
  Running,      ///< some process holds its lock now
  Failed,       ///< record says failed, or its results are damaged (a later sweep retries it)
  Interrupted,  ///< started, but no record and no process: the sweep died; rerun to redo it
  NotStarted,
};

const char* to_string(RunState state);

struct RunStatus {
  const SweepRun* run = nullptr;
  RunState state = RunState::NotStarted;
  std::string error;  ///< failures: the last error line
};

/// Loads DIR/sweep.yaml (ilpo::InputError when it is missing) and each run's state.
struct SweepStatus {
  Sweep sweep;
  std::vector<RunStatus> runs;
};
SweepStatus read_status(const std::string& out_dir);

/// Counts, then every run that is not finished or not started, one per line.
std::string describe(const SweepStatus& status, const std::string& out_dir);

}  // namespace ilpo::sweep

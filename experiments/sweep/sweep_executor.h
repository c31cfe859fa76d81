#pragma once
/// Runs a sweep's runs (one shard of them) in parallel child processes, resumably.
///
/// Each run is `ilpo run runs/<id>/sweep_config.yaml --out runs/<id>` in its own process
/// (a fork of the sweep or a fresh exec of this binary, single-threaded), logging to
/// runs/<id>/log.txt, while the sweep holds runs/<id>/running.lock. When the process exits the
/// sweep writes runs/<id>/sweep_run.json (ok or failed) and rebuilds the merged CSVs. Runs whose
/// record says ok are skipped; any other run is redone in its directory, where `ilpo run` resumes
/// what the last attempt left (its finished seeds, its step-1 checkpoint); a run whose lock another
/// process holds (another shard or sweep on the same directory) is left to that process. Before the
/// runs: every demonstration dataset they need is generated once, and with ilpo.share_step1 each
/// (case, grid point) trains step 1 once in step1/<group id>/ (under a lock), every seed's run then
/// loading it.

#include <cstddef>
#include <string>
#include <vector>

#include "experiments/sweep/child_process.h"
#include "experiments/sweep/completion_record.h"
#include "experiments/sweep/sweep_spec.h"

namespace ilpo::sweep {

struct SweepOptions {
  std::string out_dir;
  int jobs = 1;
  size_t shard_index = 0;
  size_t shard_count = 1;
  /// Only the shared steps (demonstrations, shared step-1 models), then return: what a Slurm
  /// preparation job does before the array that depends on it.
  bool prepare_only = false;
  /// Set: each run is a fork of the sweep calling this (child_process.h), which saves the
  /// binary's start-up per run; empty: each run is a fresh exec of the binary.
  InProcessCommand run_in_fork;
};

struct SweepOutcome {
  size_t selected = 0;          ///< runs in this shard
  size_t already_finished = 0;  ///< skipped: finished before this sweep started
  size_t finished = 0;          ///< finished in this sweep
  size_t elsewhere = 0;         ///< left to another process that holds their lock
  std::vector<CompletionRecord> failures;
};

/// Whether run `index` belongs to shard `shard_index` of `shard_count`.
inline bool in_shard(size_t index, size_t shard_index, size_t shard_count) {
  return index % shard_count == shard_index;
}

SweepOutcome execute_sweep(const Sweep& sweep, const SweepOptions& options);

}  // namespace ilpo::sweep

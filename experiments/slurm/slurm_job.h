#pragma once
/// A sweep as Slurm jobs: one preparation job (demonstrations and shared step-1 models, done
/// once) and one job array that depends on it (`--dependency=afterok`), whose task i runs
/// `ilpo sweep CONFIG --shard i/n --out DIR`. When the sweep has fewer runs than the cluster's
/// MaxArraySize, n is the number of runs, so task i is run i: the scheduler packs runs of unequal
/// length as cores free up, a requeued or failed task costs one run, and a re-submission lists
/// exactly the unfinished runs in `--array`. Larger sweeps fall back to n = MaxArraySize - 1
/// shards. Tasks are requeueable and append to their logs; a task that restarts skips the runs
/// that finished and resumes the others (from their step-1 checkpoints where there are some).
///
/// Writes DIR/slurm/prepare.sbatch and DIR/slurm/sweep.sbatch (atomically); logs go to
/// DIR/slurm/logs/. Submission runs `sbatch --parsable`.

#include <cstdint>
#include <string>
#include <vector>

namespace ilpo::slurm {

/// What `ilpo sweep --slurm` passes to sbatch; empty strings and zeros mean "the cluster's
/// default".
struct SlurmOptions {
  std::string partition;
  std::string time;  ///< HH:MM:SS (or any form sbatch accepts)
  int cpus_per_task = 1;
  std::string mem;                       ///< e.g. 4G
  int max_parallel = 0;                  ///< `%K` on the array: at most K tasks at once
  std::vector<std::string> sbatch_args;  ///< passed through as #SBATCH lines
  bool submit = true;                    ///< false: only write the scripts
};

/// The sweep the jobs run.
struct SweepJob {
  std::string name;                     ///< job name suffix
  std::string ilpo_binary;              ///< absolute path of the `ilpo` that tasks run
  std::vector<std::string> sweep_args;  ///< the config path and `--set` overrides, as given
  std::string out_dir;                  ///< absolute results directory
  size_t total_runs = 0;
  std::vector<size_t> unfinished_runs;  ///< indices in the sweep's run order
};

/// "0-3,7,9-10" for {0,1,2,3,7,9,10} (sorted, unique).
std::string array_ranges(std::vector<size_t> indices);

/// How the runs map onto array tasks: task t runs `--shard t/shards`.
struct ArrayLayout {
  size_t shards = 0;
  std::vector<size_t> tasks;  ///< array indices to submit
};
ArrayLayout array_layout(size_t total_runs, const std::vector<size_t>& unfinished_runs,
                         size_t max_array_size);

std::string prepare_script(const SweepJob& job, const SlurmOptions& options);
std::string array_script(const SweepJob& job, const SlurmOptions& options,
                         const ArrayLayout& layout);

struct Submission {
  std::string prepare_script_path, array_script_path;
  std::string prepare_job_id, array_job_id;  ///< empty when not submitted
  ArrayLayout layout;
};

/// Writes both scripts; submits them when options.submit and there is something to run (throws
/// std::runtime_error with sbatch's message when it fails, ilpo::InputError when options.submit
/// and sbatch is not on the PATH).
Submission write_and_submit(const SweepJob& job, const SlurmOptions& options);

/// MaxArraySize from `scontrol show config`, or Slurm's default 1001 when that cannot be asked.
size_t cluster_max_array_size();

/// Quotes `word` for a POSIX shell.
std::string shell_quote(const std::string& word);

}  // namespace ilpo::slurm

#include "experiments/sweep/sweep_executor.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "experiments/config/experiment_config.h"
#include "experiments/runner/interrupt.h"
#include "experiments/runner/reference_returns.h"
#include "experiments/runner/run_demonstrations.h"
#include "experiments/sweep/child_process.h"
#include "experiments/sweep/shared_demonstrations.h"
#include "experiments/sweep/sweep_merge.h"
#include "ilpo/data/file_lock.h"

namespace ilpo::sweep {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// A (case, grid point)'s offline phase, trained once for all its runs (`share_offline_key`).
struct SharedOffline {
  std::string path;  ///< the file its seed writes, which every run then loads
  const methods::MethodRegistration* method = nullptr;
};

/// One process to run: a sweep run, or a (case, grid point)'s shared step-1 training.
struct Job {
  std::string id;
  fs::path dir;
  std::string config_yaml;
  size_t index = 0;
  bool is_run = true;          ///< false: a step-1 preparatory run
  std::string blocked_reason;  ///< non-empty: record a failure instead of running
  Clock::time_point not_before{};
};

struct Running {
  pid_t pid = -1;
  Job job;
  data::FileLock lock;
  Clock::time_point start;
  std::string started;
};

/// Drops the record of an earlier attempt but keeps its files: `ilpo run` into the same
/// directory with the same config resumes it (finished seeds kept, step 1 loaded from the
/// checkpoint it wrote) and starts afresh otherwise (experiments/runner/experiment_runner.h).
void forget_previous_attempt(const fs::path& dir) {
  fs::remove(dir / kRecordFile);
}

std::string format_duration(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buffer[32];
  if (s >= 3600)
    std::snprintf(buffer, sizeof buffer, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%ldm%02lds", s / 60, s % 60);
  return buffer;
}

/// Writes sweep.yaml, or checks that the one already there describes this same sweep.
void claim_directory(const Sweep& sweep, const fs::path& out) {
  std::error_code ec;
  fs::create_directories(out / "runs", ec);
  if (ec) throw InputError("--out '" + out.string() + "': " + ec.message());
  const data::FileLock lock = data::FileLock::acquire((out / "merge.lock").string());
  const fs::path path = out / "sweep.yaml";
  if (fs::exists(path)) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    if (text.str() != sweep.resolved_yaml)
      throw InputError(path.string() +
                       ": this directory holds a different sweep (its resolved config differs); "
                       "use another --out, or delete the directory to start over");
    return;
  }
  ilpo::write_file_atomically(path.string(), sweep.resolved_yaml);
}

class Executor {
 public:
  Executor(const Sweep& sweep, const SweepOptions& options)
      : sweep_(sweep), options_(options), out_(fs::absolute(options.out_dir)) {}

  SweepOutcome run() {
    std::vector<const SweepRun*> pending;
    std::vector<std::pair<const SweepRun*, std::string>> damaged;  // finished, results damaged
    for (const auto& run : sweep_.runs) {
      if (!in_shard(run.index, options_.shard_index, options_.shard_count)) continue;
      ++outcome_.selected;
      const auto record = read_completion_record(run_dir(run).string());
      std::string damage;
      if (record && record->ok()) damage = damaged_results(run_dir(run).string());
      if (record && record->ok() && damage.empty()) {
        ++outcome_.already_finished;
        continue;
      }
      if (!damage.empty()) damaged.emplace_back(&run, damage);
      pending.push_back(&run);
    }
    // Shared steps, once per distinct need, before any run.
    std::vector<size_t> groups;  // those of the pending runs, in expansion order
    std::vector<config::ExperimentConfig> configs;
    for (const SweepRun* run : pending) {
      if (std::find(groups.begin(), groups.end(), run->group) != groups.end()) continue;
      groups.push_back(run->group);
      configs.push_back(config::to_experiment_config(run_config_tree(sweep_, *run), run->id));
    }
    // Demonstrations first: a dataset that cannot be made is bad input, reported before the
    // sweep directory is touched.
    prepare_demonstrations(configs);
    if (options_.run_in_fork) preload_for_forked_runs(configs);
    runner::throw_if_interrupted();  // nothing of the sweep written yet
    claim_directory(sweep_, out_);
    for (const auto& [run, damage] : damaged) {
      // Unmarked, so that no merge takes its rows; its own resume then redoes what it cannot
      // trust (experiments/runner/experiment_runner.h).
      std::printf("sweep: %s finished, but its results are damaged (%s); running it again\n",
                  run->id.c_str(), damage.c_str());
      forget_previous_attempt(run_dir(*run));
    }
    std::printf("sweep %s: %zu runs", sweep_.base.get_string("name").c_str(), sweep_.runs.size());
    if (options_.shard_count > 1)
      std::printf(", shard %zu/%zu has %zu", options_.shard_index, options_.shard_count,
                  outcome_.selected);
    std::printf("; %zu finished before, %zu to run with --jobs %d; results in %s\n",
                outcome_.already_finished, pending.size(), options_.jobs, out_.c_str());
    std::fflush(stdout);
    // Consistent even if the last sweep died mid-way; the finished runs were checked above.
    merge_results(sweep_, out_.string(), /*verify=*/false);

    std::map<size_t, SharedOffline> step1_of_group;
    std::deque<Job> prep;
    for (size_t g = 0; g < groups.size(); ++g) {
      const size_t group = groups[g];
      const config::ExperimentConfig& c = configs[g];
      if (!c.share_offline || !c.offline_checkpoint.empty()) continue;
      const fs::path dir = out_ / "step1" / sweep_.groups[group].id;
      step1_of_group[group] = {(dir / ("seed_" + std::to_string(sweep_.seeds.front())) /
                                c.registration->offline_checkpoint_file)
                                   .string(),
                               c.registration};
      prep.push_back(step1_job(group, dir, *c.registration));
    }
    if (!prep.empty()) {
      std::printf("sweep: training step 1 once for each of %zu (case, grid point)s\n", prep.size());
      std::fflush(stdout);
      fs::create_directories(out_ / "step1");
      execute(prep);
    }
    stop_if_interrupted();
    if (options_.prepare_only) {
      for (const auto& [group, reason] : failed_prep_) {
        CompletionRecord failure;
        failure.id = "step1__" + sweep_.groups[group].id;
        failure.status = "failed";
        failure.error = reason;
        outcome_.failures.push_back(failure);
      }
      return outcome_;
    }

    std::deque<Job> jobs;
    for (const SweepRun* run : pending) {
      Job job;
      job.id = run->id;
      job.dir = run_dir(*run);
      job.index = run->index;
      config::ConfigTree tree = run_config_tree(sweep_, *run);
      const auto shared = step1_of_group.find(run->group);
      if (shared != step1_of_group.end()) {
        const auto failed = failed_prep_.find(run->group);
        if (failed != failed_prep_.end()) job.blocked_reason = failed->second;
        const methods::MethodRegistration& method = *shared->second.method;
        tree.apply_value(method.name + "." + method.offline_checkpoint_key,
                         YAML::Node(shared->second.path), "sweep");
        tree.apply_value(method.name + "." + method.share_offline_key, YAML::Node(false), "sweep");
      }
      job.config_yaml = tree.to_yaml();
      jobs.push_back(job);
    }
    remaining_ = jobs.size();
    execute(jobs);
    stop_if_interrupted();
    return outcome_;
  }

 private:
  fs::path run_dir(const SweepRun& run) const { return out_ / "runs" / run.id; }

  /// Reads the runs' datasets and computes their reference returns once, here, for the forked
  /// runs to share (dataset_memo.h, reference_returns.h). What fails is left to the runs, which
  /// record the error each as they would without this.
  static void preload_for_forked_runs(const std::vector<config::ExperimentConfig>& configs) {
    for (const config::ExperimentConfig& c : configs) {
      try {
        runner::preload_run_demonstrations(c);
      } catch (const InputError&) {
      }
      try {
        runner::preload_reference_returns(c);
      } catch (const InputError&) {
      }
    }
  }

  /// After SIGINT / SIGTERM: the merged CSVs hold every run finished so far, then Interrupted.
  void stop_if_interrupted() {
    if (!interrupting_) return;
    merge_results(sweep_, out_.string(), /*verify=*/false);
    throw runner::Interrupted(interrupting_);
  }

  Job step1_job(size_t group, const fs::path& dir, const methods::MethodRegistration& method) {
    const SweepRun& first = *std::find_if(sweep_.runs.begin(), sweep_.runs.end(),
                                          [&](const SweepRun& r) { return r.group == group; });
    config::ConfigTree tree = run_config_tree(sweep_, first);
    YAML::Node seeds(YAML::NodeType::Sequence);
    seeds.push_back(sweep_.seeds.front());
    tree.apply_value("seeds", seeds, "sweep");
    tree.apply_value("name", YAML::Node("step1__" + sweep_.groups[group].id), "sweep");
    // The offline phase only: no online phase; its checkpoint is what the runs need.
    tree.apply_value("schedule.interactions", YAML::Node(0), "sweep");
    tree.apply_value(method.name + "." + method.share_offline_key, YAML::Node(false), "sweep");
    Job job;
    job.id = "step1__" + sweep_.groups[group].id;
    job.dir = dir;
    job.config_yaml = tree.to_yaml();
    job.index = group;
    job.is_run = false;
    return job;
  }

  /// Runs `queue` with at most options_.jobs processes at once, starting them in queue order.
  void execute(std::deque<Job>& queue) {
    std::vector<Running> running;
    while (!queue.empty() || !running.empty()) {
      if (const int signal_number = runner::pending_interrupt(); signal_number && !interrupting_) {
        // Start nothing more, and ask each running run to stop at its next safe point (with
        // complete files, like `ilpo run` on its own); they resume on the next sweep.
        interrupting_ = signal_number;
        queue.clear();
        for (const Running& r : running) ::kill(r.pid, signal_number);
        std::printf("sweep: %s: stopping %zu running run(s) at their next safe point\n",
                    runner::signal_name(signal_number).c_str(), running.size());
        std::fflush(stdout);
      }
      bool progressed = false;
      const size_t queued = queue.size();
      for (size_t scanned = 0; scanned < queued && static_cast<int>(running.size()) < options_.jobs;
           ++scanned) {
        Job job = queue.front();
        queue.pop_front();
        if (job.not_before > Clock::now()) {
          queue.push_back(job);  // waiting for another process; look again later
          continue;
        }
        progressed = true;
        if (auto started = start(job, queue)) running.push_back(std::move(*started));
      }
      int status = 0;
      const pid_t pid = running.empty() ? 0 : ::waitpid(-1, &status, WNOHANG);
      if (pid > 0) {
        for (auto r = running.begin(); r != running.end(); ++r) {
          if (r->pid != pid) continue;
          finish(*r, decode_wait_status(status));
          running.erase(r);
          break;
        }
      } else if (!progressed) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    }
  }

  /// Starts `job`'s process, or settles it without one (finished elsewhere, blocked, busy).
  std::optional<Running> start(Job& job, std::deque<Job>& queue) {
    fs::create_directories(job.dir);
    data::FileLock lock = data::FileLock::try_acquire((job.dir / kLockFile).string());
    if (!lock.held()) {
      if (!job.is_run) {
        // Another sweep process trains this step 1 now: wait for it, it is needed here too.
        job.not_before = Clock::now() + std::chrono::milliseconds(200);
        queue.push_back(job);
      } else {
        ++outcome_.elsewhere;
        --remaining_;
        std::printf("sweep: %s is running in another process; left to it\n", job.id.c_str());
      }
      return std::nullopt;
    }
    if (const auto record = read_completion_record(job.dir.string()); record && record->ok()) {
      if (job.is_run) {
        ++outcome_.already_finished;  // finished by another process meanwhile
        --remaining_;
      }
      return std::nullopt;
    }
    forget_previous_attempt(job.dir);
    if (!job.blocked_reason.empty()) {
      CompletionRecord record;
      record.id = job.id;
      record.index = job.index;
      record.status = "failed";
      record.started = record.ended = utc_now();
      record.error = job.blocked_reason;
      write_completion_record(job.dir.string(), record);
      report(job, record);
      return std::nullopt;
    }
    const fs::path config_path = job.dir / kRunConfigFile;
    ilpo::write_file_atomically(config_path.string(), job.config_yaml);
    Running r;
    r.job = job;
    r.start = Clock::now();
    r.started = utc_now();
    // --overwrite: sweep.yaml already ties this directory to this sweep, and a run's resolved
    // config changes only when ilpo itself gains keys; its unfinished results are redone then.
    r.pid = start_child({"run", config_path.string(), "--out", job.dir.string(), "--overwrite"},
                        (job.dir / kLogFile).string(), options_.run_in_fork);
    r.lock = std::move(lock);
    return r;
  }

  void finish(Running& r, const ChildExit& exit) {
    if (interrupting_ && exit.exit_code != 0) {
      // Stopped on request: no record, so that it counts as interrupted and the next sweep
      // resumes it from what it left.
      r.lock.release();
      if (r.job.is_run) --remaining_;
      std::printf("sweep: %s stopped (%s); the next sweep resumes it\n", r.job.id.c_str(),
                  exit.signal ? ("killed by signal " + std::to_string(exit.signal)).c_str()
                              : ("exit status " + std::to_string(exit.exit_code)).c_str());
      std::fflush(stdout);
      return;
    }
    CompletionRecord record;
    record.id = r.job.id;
    record.index = r.job.index;
    record.exit_code = exit.exit_code;
    record.signal = exit.signal;
    record.started = r.started;
    record.ended = utc_now();
    record.seconds = std::chrono::duration<double>(Clock::now() - r.start).count();
    const bool complete = !r.job.is_run || (fs::exists(r.job.dir / "curves.csv") &&
                                            fs::exists(r.job.dir / "summary.csv"));
    record.status = exit.exit_code == 0 && complete ? "ok" : "failed";
    if (!record.ok()) {
      record.error = last_error_line((r.job.dir / kLogFile).string());
      if (exit.signal) record.error = "killed by signal " + std::to_string(exit.signal);
      if (record.error.empty()) record.error = "exit status " + std::to_string(exit.exit_code);
    }
    write_completion_record(r.job.dir.string(), record);
    r.lock.release();
    if (r.job.is_run) {
      session_seconds_ += record.seconds;
      ++session_runs_;
      merge_results(sweep_, out_.string(), /*verify=*/false);
    } else if (!record.ok()) {
      failed_prep_[r.job.index] = "step 1 (" + r.job.dir.string() + ") failed: " + record.error;
    }
    report(r.job, record);
  }

  void report(const Job& job, const CompletionRecord& record) {
    if (!job.is_run) {
      std::printf("sweep: step 1 %s %s in %.1f s%s%s\n", job.id.c_str(),
                  record.ok() ? "trained" : "FAILED", record.seconds, record.ok() ? "" : ": ",
                  record.error.c_str());
      std::fflush(stdout);
      return;
    }
    --remaining_;
    if (record.ok())
      ++outcome_.finished;
    else
      outcome_.failures.push_back(record);
    const size_t done = outcome_.already_finished + outcome_.finished + outcome_.failures.size();
    const double mean = session_runs_ ? session_seconds_ / static_cast<double>(session_runs_) : 0;
    const double eta =
        mean * static_cast<double>(remaining_) / static_cast<double>(std::max(1, options_.jobs));
    std::printf("[%zu/%zu] %s %s (%.1f s); %zu failed; ETA %s\n", done, outcome_.selected,
                job.id.c_str(), record.ok() ? "ok" : ("FAILED: " + record.error).c_str(),
                record.seconds, outcome_.failures.size(), format_duration(eta).c_str());
    std::fflush(stdout);
  }

  const Sweep& sweep_;
  const SweepOptions& options_;
  const fs::path out_;
  SweepOutcome outcome_;
  std::map<size_t, std::string> failed_prep_;
  size_t remaining_ = 0;
  int interrupting_ = 0;  ///< the signal that asked the sweep to stop, 0 while none has
  double session_seconds_ = 0.0;
  size_t session_runs_ = 0;
};

}  // namespace

SweepOutcome execute_sweep(const Sweep& sweep, const SweepOptions& options) {
  return Executor(sweep, options).run();
}

}  // namespace ilpo::sweep

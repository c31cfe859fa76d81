// `ilpo sweep CONFIG.yaml [--set k=v ...] [--jobs N] [--out DIR] [--shard i/n] [--dry-run]`,
// `ilpo sweep CONFIG.yaml --slurm [...]` (a Slurm job array, experiments/slurm/slurm_job.h),
// `ilpo sweep status DIR` and `ilpo sweep merge DIR` (docs/sweeps.md).
#include <cstdio>
#include <filesystem>
#include <memory>

#include "base/input_error.h"
#include "experiments/cli/cli_checks.h"
#include "experiments/cli/commands.h"
#include "experiments/runner/interrupt.h"
#include "experiments/slurm/slurm_job.h"
#include "experiments/sweep/completion_record.h"
#include "experiments/sweep/sweep_executor.h"
#include "experiments/sweep/sweep_merge.h"
#include "experiments/sweep/sweep_spec.h"
#include "experiments/sweep/sweep_status.h"

namespace ilpo::cli {

namespace {

struct SweepArgs {
  std::string config_path;
  std::vector<std::string> overrides;
  std::string out_dir;
  std::string shard;
  int jobs = 1;
  bool dry_run = false;
  bool prepare_only = false;
  bool slurm = false;
  slurm::SlurmOptions slurm_options;
  bool no_submit = false;
  bool exec_runs = false;
};

void parse_shard(const std::string& text, sweep::SweepOptions& options) {
  const auto slash = text.find('/');
  const std::string expected = "--shard '" + text + "': expected i/n with 0 <= i < n, e.g. 0/4";
  if (slash == std::string::npos) throw InputError(expected);
  try {
    size_t used_i = 0, used_n = 0;
    const long i = std::stol(text.substr(0, slash), &used_i);
    const long n = std::stol(text.substr(slash + 1), &used_n);
    if (used_i != slash || used_n != text.size() - slash - 1 || n < 1 || i < 0 || i >= n)
      throw InputError(expected);
    options.shard_index = static_cast<size_t>(i);
    options.shard_count = static_cast<size_t>(n);
  } catch (const std::logic_error&) {
    throw InputError(expected);
  }
}

void list_runs(const sweep::Sweep& sweep, const sweep::SweepOptions& options) {
  size_t selected = 0;
  for (const auto& run : sweep.runs) {
    if (!sweep::in_shard(run.index, options.shard_index, options.shard_count)) continue;
    ++selected;
    std::printf("%4zu  %s ", run.index, run.id.c_str());
    for (size_t k = 0; k < sweep.swept_keys.size(); ++k)
      if (!run.swept_values[k].empty())
        std::printf(" %s=%s", sweep.swept_keys[k].c_str(), run.swept_values[k].c_str());
    std::printf(" seeds=[%llu]\n", static_cast<unsigned long long>(run.seed));
  }
  std::printf("%zu runs", sweep.runs.size());
  if (options.shard_count > 1)
    std::printf(" (shard %zu/%zu: %zu)", options.shard_index, options.shard_count, selected);
  std::printf(": %zu (case, grid point)s x %zu seeds; results would go to %s\n",
              sweep.groups.size(), sweep.seeds.size(), options.out_dir.c_str());
}

/// Writes (and submits) the Slurm jobs for the runs that are not finished.
void submit_to_slurm(const SweepArgs& args, const sweep::Sweep& sweep, const std::string& out) {
  namespace fs = std::filesystem;
  slurm::SweepJob job;
  job.name = sweep.base.get_string("name");
  job.ilpo_binary = fs::read_symlink("/proc/self/exe").string();
  job.sweep_args.push_back(fs::absolute(args.config_path).string());
  for (const auto& assignment : args.overrides) {
    job.sweep_args.push_back("--set");
    job.sweep_args.push_back(assignment);
  }
  job.out_dir = fs::absolute(out).lexically_normal().string();
  job.total_runs = sweep.runs.size();
  for (const auto& run : sweep.runs) {
    const auto record =
        sweep::read_completion_record((fs::path(job.out_dir) / "runs" / run.id).string());
    if (!record || !record->ok()) job.unfinished_runs.push_back(run.index);
  }
  slurm::SlurmOptions options = args.slurm_options;
  options.submit = !args.no_submit;
  const slurm::Submission submission = slurm::write_and_submit(job, options);
  std::printf("slurm: %zu of %zu runs unfinished; --array=%s over %zu shards\n",
              job.unfinished_runs.size(), job.total_runs,
              slurm::array_ranges(submission.layout.tasks).c_str(), submission.layout.shards);
  std::printf("  %s\n  %s\n", submission.prepare_script_path.c_str(),
              submission.array_script_path.c_str());
  if (job.unfinished_runs.empty())
    std::printf("slurm: nothing to submit: every run is finished\n");
  else if (!submission.array_job_id.empty())
    std::printf("slurm: submitted preparation job %s and array job %s (after it)\n",
                submission.prepare_job_id.c_str(), submission.array_job_id.c_str());
  else
    std::printf(
        "slurm: not submitted (--no-submit): sbatch %s, then sbatch "
        "--dependency=afterok:<its id> %s\n",
        submission.prepare_script_path.c_str(), submission.array_script_path.c_str());
  std::printf("status: ilpo sweep status %s\n", job.out_dir.c_str());
}

void run_sweep(const SweepArgs& args) {
  if (args.config_path.empty())
    throw InputError("ilpo sweep: expected a config file (or `status DIR`, `merge DIR`)");
  const sweep::Sweep sweep = sweep::load_sweep(args.config_path, args.overrides);
  sweep::SweepOptions options;
  options.jobs = args.jobs;
  options.out_dir = args.out_dir.empty() ? "runs/" + sweep.base.get_string("name") : args.out_dir;
  if (!args.shard.empty()) parse_shard(args.shard, options);
  if (args.dry_run) {
    list_runs(sweep, options);
    return;
  }
  if (args.slurm) {
    if (!args.shard.empty() || args.prepare_only)
      throw InputError("--slurm: --shard and --prepare-only are for the jobs it writes");
    submit_to_slurm(args, sweep, options.out_dir);
    return;
  }
  options.prepare_only = args.prepare_only;
  if (!args.exec_runs) {
    // Runs fork from this process, so it must hold single-threaded libraries: restart it once
    // with the thread variables at 1 (what every run gets anyway) if it was not started so.
    if (!sweep::single_threaded_environment()) sweep::reexec_single_threaded();
    if (sweep::single_threaded_environment())
      options.run_in_fork = [](const std::vector<std::string>& run_args) {
        std::vector<std::string> text{"ilpo"};
        text.insert(text.end(), run_args.begin(), run_args.end());
        std::vector<char*> argv;
        for (auto& a : text) argv.push_back(a.data());
        return run_command_line(static_cast<int>(argv.size()), argv.data(), "ilpo run");
      };
  }
  runner::install_interrupt_handlers();
  sweep::SweepOutcome outcome;
  try {
    outcome = sweep::execute_sweep(sweep, options);
  } catch (const runner::Interrupted& e) {
    std::fprintf(stderr,
                 "ilpo sweep: %s: finished runs kept and merged in %s; run the same command "
                 "again to resume the rest\n",
                 e.what(), options.out_dir.c_str());
    set_exit_status(e.exit_status());
    return;
  }
  const size_t finished = outcome.already_finished + outcome.finished;
  std::printf("sweep: %zu of %zu runs finished (%zu now, %zu before)", finished, outcome.selected,
              outcome.finished, outcome.already_finished);
  if (outcome.elsewhere) std::printf(", %zu running in another process", outcome.elsewhere);
  std::printf(", %zu failed\n", outcome.failures.size());
  for (const auto& failure : outcome.failures)
    std::printf("  FAILED %s: %s (log: %s/runs/%s/log.txt)\n", failure.id.c_str(),
                failure.error.c_str(), options.out_dir.c_str(), failure.id.c_str());
  std::printf("curves: %s/curves.csv\n", options.out_dir.c_str());
  if (!outcome.failures.empty()) set_exit_status(1);
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  auto* cmd = app.add_subcommand(
      "sweep", "run a config's sweep block: a grid of runs in parallel processes, resumable");
  cmd->add_option("config", args->config_path, "YAML config with a sweep: block");
  cmd->add_option("--set", args->overrides,
                  "override a base key: --set ilpo.epochs=3; --set seeds=5 replaces sweep.seeds");
  cmd->add_option("--jobs,-j", args->jobs, "runs at once, each a single-threaded process")
      ->check(kPositive);
  cmd->add_option("--out", args->out_dir, "sweep directory (default runs/NAME)");
  cmd->add_option("--shard", args->shard, "run only runs with index % n == i (i/n, 0-based)");
  cmd->add_flag("--dry-run", args->dry_run, "list the runs (id and overrides) and exit");
  cmd->add_flag("--exec-runs", args->exec_runs,
                "start each run as a fresh process of the binary instead of a fork of the sweep "
                "(slower by the binary's start-up per run)");
  cmd->add_flag("--prepare-only", args->prepare_only,
                "only the shared steps (demonstrations, shared step 1), then exit");
  cmd->add_flag("--slurm", args->slurm,
                "write DIR/slurm/*.sbatch (a preparation job and a job array) and submit them");
  cmd->add_option("--partition", args->slurm_options.partition, "--slurm: partition");
  cmd->add_option("--time", args->slurm_options.time, "--slurm: time limit per task (HH:MM:SS)");
  cmd->add_option("--cpus-per-task", args->slurm_options.cpus_per_task,
                  "--slurm: cores per task (also its --jobs)")
      ->check(kPositive);
  cmd->add_option("--mem", args->slurm_options.mem, "--slurm: memory per task (e.g. 4G)");
  cmd->add_option("--max-parallel", args->slurm_options.max_parallel,
                  "--slurm: at most K array tasks at once (%K)")
      ->check(kPositive);
  cmd->add_option("--sbatch-arg", args->slurm_options.sbatch_args,
                  "--slurm: extra #SBATCH line, e.g. --sbatch-arg=--qos=low");
  cmd->add_flag("--no-submit", args->no_submit, "--slurm: only write the scripts");

  auto status_dir = std::make_shared<std::string>();
  auto* status = cmd->add_subcommand("status", "finished, running, failed and unstarted runs");
  status->add_option("dir", *status_dir, "the sweep's --out directory")->required();
  status->callback([status_dir] {
    const auto s = sweep::read_status(*status_dir);
    std::fputs(sweep::describe(s, *status_dir).c_str(), stdout);
  });

  auto merge_dir = std::make_shared<std::string>();
  auto* merge =
      cmd->add_subcommand("merge", "rebuild curves.csv and summary.csv from finished runs");
  merge->add_option("dir", *merge_dir, "the sweep's --out directory")->required();
  merge->callback([merge_dir] {
    const auto s = sweep::read_status(*merge_dir);
    const auto merged = sweep::merge_results(s.sweep, *merge_dir);
    std::printf("merged %zu of %zu runs (%zu curve rows) into %s/curves.csv and summary.csv\n",
                merged.runs, s.sweep.runs.size(), merged.curve_rows, merge_dir->c_str());
  });

  cmd->callback([args, cmd] {
    if (cmd->got_subcommand("status") || cmd->got_subcommand("merge")) return;
    run_sweep(*args);
  });
}

}  // namespace ilpo::cli

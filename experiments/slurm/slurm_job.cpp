#include "experiments/slurm/slurm_job.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include "base/input_error.h"
#include "base/atomic_file.h"

namespace ilpo::slurm {

namespace fs = std::filesystem;

namespace {

constexpr size_t kDefaultMaxArraySize = 1001;  // Slurm's default MaxArraySize

struct CommandOutput {
  int status = -1;
  std::string text;  // stdout and stderr together
};

CommandOutput capture(const std::string& command) {
  CommandOutput out;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return out;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    out.text.append(buffer.data(), n);
  const int raw = ::pclose(pipe);
  out.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  return out;
}

bool on_path(const std::string& program) {
  return capture("command -v " + program + " >/dev/null").status == 0;
}

std::string trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  size_t start = 0;
  while (start < s.size() && std::isspace(static_cast<unsigned char>(s[start]))) ++start;
  return s.substr(start);
}

/// The #SBATCH lines both scripts share.
std::string common_header(const SweepJob& job, const SlurmOptions& options,
                          const std::string& job_name, const std::string& log_pattern,
                          const std::string& extra_lines = "") {
  std::ostringstream s;
  s << "#!/bin/bash\n";
  s << "#SBATCH --job-name=" << job_name << "\n";
  s << "#SBATCH --output=" << (fs::path(job.out_dir) / "slurm" / "logs" / log_pattern).string()
    << "\n";
  s << "#SBATCH --open-mode=append\n";  // a requeued task adds to its log instead of losing it
  s << "#SBATCH --cpus-per-task=" << options.cpus_per_task << "\n";
  if (!options.partition.empty()) s << "#SBATCH --partition=" << options.partition << "\n";
  if (!options.time.empty()) s << "#SBATCH --time=" << options.time << "\n";
  if (!options.mem.empty()) s << "#SBATCH --mem=" << options.mem << "\n";
  for (const auto& arg : options.sbatch_args) s << "#SBATCH " << arg << "\n";
  s << extra_lines;
  s << "set -euo pipefail\n";
  // Small networks: one intra-op thread per run; parallelism comes from tasks and --jobs.
  s << "export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1\n";
  return s.str();
}

std::string sweep_command(const SweepJob& job) {
  std::ostringstream s;
  s << shell_quote(job.ilpo_binary) << " sweep";
  for (const auto& arg : job.sweep_args) s << " " << shell_quote(arg);
  s << " --out " << shell_quote(job.out_dir);
  return s.str();
}

std::string submit_script(const std::string& script, const std::vector<std::string>& extra) {
  std::string command = "sbatch --parsable";
  for (const auto& arg : extra) command += " " + shell_quote(arg);
  command += " " + shell_quote(script);
  const CommandOutput out = capture(command);
  const std::string text = trim(out.text);
  if (out.status != 0)
    throw std::runtime_error("sbatch " + script + " failed (exit " + std::to_string(out.status) +
                             "): " + text);
  // --parsable prints "jobid" or "jobid;cluster"; warnings may come on lines before it.
  const std::string last = text.substr(text.find_last_of('\n') + 1);
  return last.substr(0, last.find(';'));
}

}  // namespace

std::string shell_quote(const std::string& word) {
  if (!word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                              "0123456789_-./=:,+@%") == std::string::npos)
    return word;
  std::string quoted = "'";
  for (const char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string array_ranges(std::vector<size_t> indices) {
  std::sort(indices.begin(), indices.end());
  indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
  std::ostringstream s;
  for (size_t i = 0; i < indices.size();) {
    size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    if (i > 0) s << ",";
    s << indices[i];
    if (j > i) s << "-" << indices[j];
    i = j + 1;
  }
  return s.str();
}

ArrayLayout array_layout(size_t total_runs, const std::vector<size_t>& unfinished_runs,
                         size_t max_array_size) {
  ArrayLayout layout;
  if (total_runs == 0) return layout;
  // Array indices must stay below MaxArraySize.
  layout.shards = std::min(total_runs, std::max<size_t>(max_array_size, 2) - 1);
  std::set<size_t> tasks;
  for (const size_t run : unfinished_runs) tasks.insert(run % layout.shards);
  layout.tasks.assign(tasks.begin(), tasks.end());
  return layout;
}

std::string prepare_script(const SweepJob& job, const SlurmOptions& options) {
  return common_header(job, options, "ilpo-prepare-" + job.name, "prepare_%j.out") + "exec " +
         sweep_command(job) + " --prepare-only\n";
}

std::string array_script(const SweepJob& job, const SlurmOptions& options,
                         const ArrayLayout& layout) {
  std::string array_line = "#SBATCH --array=" + array_ranges(layout.tasks);
  if (options.max_parallel > 0) array_line += "%" + std::to_string(options.max_parallel);
  // Preempted or failed on a lost node: back in the queue; the sweep resumes what is unfinished.
  array_line += "\n#SBATCH --requeue\n";
  return common_header(job, options, "ilpo-" + job.name, "task_%a.out", array_line) + "exec " +
         sweep_command(job) + " --shard \"$SLURM_ARRAY_TASK_ID/" + std::to_string(layout.shards) +
         "\" --jobs \"${SLURM_CPUS_PER_TASK:-1}\"\n";
}

size_t cluster_max_array_size() {
  if (!on_path("scontrol")) return kDefaultMaxArraySize;
  const CommandOutput out = capture("scontrol show config");
  if (out.status != 0) return kDefaultMaxArraySize;
  std::istringstream lines(out.text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("MaxArraySize", 0) != 0) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos) break;
    try {
      return std::stoul(trim(line.substr(eq + 1)));
    } catch (const std::exception&) {
      break;
    }
  }
  return kDefaultMaxArraySize;
}

Submission write_and_submit(const SweepJob& job, const SlurmOptions& options) {
  const fs::path slurm_dir = fs::path(job.out_dir) / "slurm";
  fs::create_directories(slurm_dir / "logs");
  Submission submission;
  submission.layout =
      array_layout(job.total_runs, job.unfinished_runs,
                   options.submit ? cluster_max_array_size() : kDefaultMaxArraySize);
  submission.prepare_script_path = (slurm_dir / "prepare.sbatch").string();
  submission.array_script_path = (slurm_dir / "sweep.sbatch").string();
  ilpo::write_file_atomically(submission.prepare_script_path, prepare_script(job, options));
  ilpo::write_file_atomically(submission.array_script_path,
                              array_script(job, options, submission.layout));
  if (!options.submit || submission.layout.tasks.empty()) return submission;
  if (!on_path("sbatch"))
    throw InputError("--slurm: sbatch is not on the PATH (scripts written to " +
                     slurm_dir.string() + "; use --no-submit to only write them)");
  submission.prepare_job_id = submit_script(submission.prepare_script_path, {});
  submission.array_job_id = submit_script(submission.array_script_path,
                                          {"--dependency=afterok:" + submission.prepare_job_id});
  return submission;
}

}  // namespace ilpo::slurm

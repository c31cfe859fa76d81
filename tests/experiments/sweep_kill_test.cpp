// Kills whole sweeps (SIGKILL to the process group) at several moments and checks that resuming
// gives exactly the rows of an uninterrupted sweep, and that no killed state ever shows a
// partial run in the merged CSV.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <thread>

#include "sweep_support.h"

namespace fs = std::filesystem;

namespace {

/// Starts `ilpo sweep ...` in its own process group, output discarded.
pid_t start_sweep(const std::vector<std::string>& args) {
  std::vector<std::string> text = {ILPO_BINARY, "sweep"};
  text.insert(text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    const int null_fd = ::open("/dev/null", O_WRONLY);
    ::dup2(null_fd, STDOUT_FILENO);
    ::dup2(null_fd, STDERR_FILENO);
    ::execv(ILPO_BINARY, argv.data());
    ::_exit(127);
  }
  ::setpgid(pid, pid);
  return pid;
}

/// Every run in the merged CSV has all of its rows (interactions 0, 50, 100) exactly once.
void check_no_partial_runs(const fs::path& curves) {
  if (!fs::exists(curves)) return;
  std::map<std::string, int> rows;
  const auto lines = text_lines(read_text(curves));
  for (size_t i = 1; i < lines.size(); ++i) ++rows[split_csv_line(lines[i])[0]];
  for (const auto& [run, count] : rows) {
    INFO(run);
    CHECK(count == 3);
  }
}

}  // namespace

TEST_CASE("sweeps killed with SIGKILL at any moment resume to the uninterrupted result",
          "[.slow][sweep][cli]") {
  TempDir dir("sweep-kill");
  // 24 runs of random and expert actions: each takes milliseconds once forked (their reference
  // returns are computed before the fork), so there must be enough of them for five kills to
  // land before the last one finishes.
  constexpr size_t kRuns = 24;
  write_text(dir.path / "s.yaml", tiny_sweep_yaml(6));
  const std::string config = dir.str() + "/s.yaml";
  const auto whole = run_ilpo("sweep " + config + " --jobs 2 --out " + dir.str() + "/whole");
  REQUIRE(whole.status == 0);
  const std::string out = dir.str() + "/killed";
  // Kill moments tied to progress (not only to time, which a loaded machine stretches): right at
  // the start, and just after the k-th completion record of the directory appears.
  auto records = [&] {
    size_t n = 0;
    if (fs::exists(fs::path(out) / "runs"))
      for (const auto& run : fs::directory_iterator(fs::path(out) / "runs"))
        n += fs::exists(run.path() / "sweep_run.json");
    return n;
  };
  int attempt = 0;
  for (const size_t more : {0, 1, 1, 2, 3}) {
    const size_t target = records() + more;
    const pid_t pid = start_sweep({config, "--jobs", "2", "--out", out});
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (more > 0 && records() < target && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    std::this_thread::sleep_for(std::chrono::milliseconds(5 * attempt));
    // Alternately the whole process group, and the sweep alone (its runs must die with it).
    ::kill(attempt++ % 2 ? pid : -pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    INFO("kill " << attempt << ", " << records() << " records");
    check_no_partial_runs(fs::path(out) / "curves.csv");
  }
  CHECK(records() < kRuns);  // the kills did interrupt the sweep
  const auto resumed = run_ilpo("sweep " + config + " --jobs 2 --out " + out);
  INFO(resumed.output);
  REQUIRE(resumed.status == 0);
  CHECK(csv_without_wall_seconds(fs::path(out) / "curves.csv") ==
        csv_without_wall_seconds(dir.path / "whole/curves.csv"));
  CHECK(read_text(fs::path(out) / "summary.csv") == read_text(dir.path / "whole/summary.csv"));
}

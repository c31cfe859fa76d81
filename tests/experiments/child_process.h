#pragma once
// Runs the real `ilpo` binary as a child process with stdout and stderr kept apart, reporting
// whether it exited (and with what status) or was killed by a signal; several at once when
// asked. Unlike cli_support.h's run_ilpo there is no shell in between, so a crash shows up as
// the child's own signal, and a test can signal a run while it works.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

struct ChildResult {
  bool exited = false;
  int exit_status = -1;  ///< when exited
  int signal = 0;        ///< when killed by a signal
  std::string out, err;
  std::string describe() const {
    return exited ? "exit status " + std::to_string(exit_status)
                  : "killed by signal " + std::to_string(signal);
  }
};

class IlpoChild {
 public:
  /// Starts `ilpo ARGS...`, its output going to files under `log_dir` (which must exist).
  IlpoChild(const std::vector<std::string>& args, const std::filesystem::path& log_dir) {
    static int counter = 0;
    const std::string tag = std::to_string(::getpid()) + "-" + std::to_string(counter++);
    out_path_ = (log_dir / ("out-" + tag)).string();
    err_path_ = (log_dir / ("err-" + tag)).string();
    std::vector<std::string> argv_text{ILPO_BINARY};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      const int out = ::open(out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = ::open(err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (out < 0 || err < 0) ::_exit(126);
      ::dup2(out, 1);
      ::dup2(err, 2);
      ::setenv("OMP_NUM_THREADS", "1", 1);
      ::setenv("OPENBLAS_NUM_THREADS", "1", 1);
      std::vector<char*> argv;
      for (auto& a : argv_text) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
  }
  IlpoChild(const IlpoChild&) = delete;
  IlpoChild& operator=(const IlpoChild&) = delete;
  ~IlpoChild() {
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      int raw = 0;
      ::waitpid(pid_, &raw, 0);
    }
  }

  void send(int signal_number) { ::kill(pid_, signal_number); }

  /// Whether it has ended (and then fills the result).
  bool poll() {
    if (reaped_) return true;
    int raw = 0;
    if (::waitpid(pid_, &raw, WNOHANG) != pid_) return false;
    finish(raw);
    return true;
  }

  ChildResult wait() {
    if (!reaped_) {
      int raw = 0;
      ::waitpid(pid_, &raw, 0);
      finish(raw);
    }
    return result_;
  }

  /// stdout so far (the child may still be writing).
  std::string output_so_far() const { return read(out_path_) + read(err_path_); }

 private:
  static std::string read(const std::string& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  void finish(int raw) {
    reaped_ = true;
    result_.exited = WIFEXITED(raw);
    if (result_.exited) result_.exit_status = WEXITSTATUS(raw);
    if (WIFSIGNALED(raw)) result_.signal = WTERMSIG(raw);
    result_.out = read(out_path_);
    result_.err = read(err_path_);
    std::filesystem::remove(out_path_);
    std::filesystem::remove(err_path_);
  }

  pid_t pid_ = -1;
  bool reaped_ = false;
  std::string out_path_, err_path_;
  ChildResult result_;
};

/// Runs `ilpo ARGS` and waits.
inline ChildResult run_ilpo_child(const std::vector<std::string>& args,
                                  const std::filesystem::path& log_dir) {
  IlpoChild child(args, log_dir);
  return child.wait();
}

/// Runs every command, `parallel` at a time; results in the commands' order.
/// A child still running after `timeout_seconds` is killed (SIGKILL) and reported as such.
inline std::vector<ChildResult> run_ilpo_children(
    const std::vector<std::vector<std::string>>& commands, const std::filesystem::path& log_dir,
    size_t parallel = 2, double timeout_seconds = 120) {
  using Clock = std::chrono::steady_clock;
  struct Running {
    size_t index;
    std::unique_ptr<IlpoChild> child;
    Clock::time_point deadline;
  };
  std::vector<ChildResult> results(commands.size());
  std::vector<Running> running;
  size_t next = 0;
  while (next < commands.size() || !running.empty()) {
    while (running.size() < parallel && next < commands.size()) {
      running.push_back({next, std::make_unique<IlpoChild>(commands[next], log_dir),
                         Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double>(timeout_seconds))});
      ++next;
    }
    bool any = false;
    for (size_t i = 0; i < running.size();) {
      if (Clock::now() > running[i].deadline) running[i].child->send(SIGKILL);
      if (running[i].child->poll()) {
        results[running[i].index] = running[i].child->wait();
        running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
        any = true;
      } else {
        ++i;
      }
    }
    if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return results;
}

/// Polls `condition` until it holds (true), `child` exits or `seconds` pass (false).
inline bool wait_until(const std::function<bool()>& condition, IlpoChild& child, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    if (child.poll()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

/// Lines of `text` that are not spdlog's informational lines.
inline std::vector<std::string> non_log_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line.find("] [info] ") == std::string::npos) lines.push_back(line);
  return lines;
}

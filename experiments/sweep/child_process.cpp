#include "experiments/sweep/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <stdexcept>

#include "base/input_error.h"
#include "experiments/runner/interrupt.h"

extern char** environ;

namespace ilpo::sweep {

namespace {

const char* const kThreadVariables[] = {"OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS",
                                        "MKL_NUM_THREADS"};

/// The binary's path, for the children's argv[0] (what ps shows).
std::string self_executable() {
  char buffer[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buffer, sizeof buffer - 1);
  if (n <= 0) throw std::runtime_error("cannot resolve /proc/self/exe");
  return std::string(buffer, static_cast<size_t>(n));
}

/// The environment with every thread-count variable forced to 1: runs in parallel processes
/// must not each spawn one thread per core.
std::vector<std::string> child_environment() {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    const std::string entry = *e;
    bool replaced = false;
    for (const char* name : kThreadVariables)
      replaced = replaced || entry.rfind(std::string(name) + "=", 0) == 0;
    if (!replaced) env.push_back(entry);
  }
  for (const char* name : kThreadVariables) env.push_back(std::string(name) + "=1");
  // The sweep passes SIGINT / SIGTERM on to its runs (sweep_executor.cpp): one request each.
  env.push_back(std::string(runner::kParentForwardsSignals) + "=1");
  return env;
}

/// Points the child's standard streams at /dev/null and the log, and makes it die with the sweep.
void redirect_child(pid_t parent, int log) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(127);  // the sweep died before prctl took effect
  const int null_in = ::open("/dev/null", O_RDONLY);
  if (null_in >= 0) ::dup2(null_in, STDIN_FILENO);
  ::dup2(log, STDOUT_FILENO);
  ::dup2(log, STDERR_FILENO);
}

/// The forked child: the sweep process is single-threaded here (it only waits for its
/// children), so after fork the whole program is in a consistent state and may run normally.
[[noreturn]] void run_forked_child(const std::vector<std::string>& args,
                                   const InProcessCommand& run, pid_t parent, int log) {
  redirect_child(parent, log);
  ::setenv(runner::kParentForwardsSignals, "1", 1);
  int status = 1;
  try {
    status = run(args);
  } catch (...) {  // run_command_line catches everything; this is only a last guard
    std::fputs("ilpo sweep: internal error: the run ended with an exception\n", stderr);
  }
  std::cout.flush();
  std::fflush(nullptr);
  // _exit: the sweep's own exit handlers and static destructors are not the run's to call.
  ::_exit(status);
}

}  // namespace

bool single_threaded_environment() {
  for (const char* name : kThreadVariables) {
    const char* value = std::getenv(name);
    if (value == nullptr || std::string(value) != "1") return false;
  }
  return true;
}

void reexec_single_threaded() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> args;
  for (size_t begin = 0; begin < text.size();) {
    const size_t end = text.find('\0', begin);
    args.push_back(text.substr(begin, end - begin));
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  if (args.empty()) return;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  for (const char* name : kThreadVariables) ::setenv(name, "1", 1);
  std::cout.flush();
  std::fflush(nullptr);
  ::execv("/proc/self/exe", argv.data());
}

pid_t start_child(const std::vector<std::string>& args, const std::string& log_path,
                  const InProcessCommand& in_process) {
  const int log = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log < 0) throw InputError(log_path + ": cannot create log file: " + std::strerror(errno));
  if (in_process) {
    const pid_t parent = ::getpid();
    std::cout.flush();
    std::fflush(nullptr);  // or the child would write the sweep's buffered output again
    const pid_t pid = ::fork();
    if (pid < 0) {
      ::close(log);
      throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
    }
    if (pid == 0) run_forked_child(args, in_process, parent, log);
    ::close(log);
    return pid;
  }
  // Everything the exec'd child needs is prepared before fork: between fork and exec only
  // async-signal-safe calls are made.
  const std::string exe = self_executable();
  std::vector<std::string> argv_text = {exe};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_text = child_environment();
  std::vector<char*> envp;
  for (auto& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);

  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(log);
    throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  }
  if (pid == 0) {
    redirect_child(parent, log);
    // /proc/self/exe rather than its resolved path: the sweep's runs keep running the binary the
    // sweep started with when it is rebuilt meanwhile (the old file is then "(deleted)", and
    // only this link still reaches it), and a sweep never mixes two builds' results.
    ::execve("/proc/self/exe", argv.data(), envp.data());
    static const char kMessage[] = "ilpo sweep: error: cannot execute the ilpo binary\n";
    [[maybe_unused]] const ssize_t ignored = ::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
    ::_exit(127);
  }
  ::close(log);
  return pid;
}

ChildExit decode_wait_status(int status) {
  ChildExit exit;
  if (WIFEXITED(status)) exit.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) exit.signal = WTERMSIG(status);
  return exit;
}

}  // namespace ilpo::sweep

#pragma once
/// Starts one run as a child process: this same binary (/proc/self/exe) with the given arguments,
/// stdout and stderr appended to a log file, stdin from /dev/null, single-threaded BLAS/OpenMP.
/// The child is killed when the sweep process dies (PR_SET_PDEATHSIG), so a killed sweep leaves
/// no orphan still writing into a run directory that the next sweep is about to clean.

#include <sys/types.h>

#include <string>
#include <vector>

namespace ilpo::sweep {

pid_t start_child(const std::vector<std::string>& args, const std::string& log_path);

/// How a child ended, from waitpid's status.
struct ChildExit {
  int exit_code = -1;  ///< -1 when killed by a signal
  int signal = 0;
};
ChildExit decode_wait_status(int status);

}  // namespace ilpo::sweep

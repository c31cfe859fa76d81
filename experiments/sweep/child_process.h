#pragma once
/// Starts one run as a child process: this same binary (/proc/self/exe) with the given arguments,
/// stdout and stderr appended to a log file, stdin from /dev/null, single-threaded BLAS/OpenMP.
/// The child is killed when the sweep process dies (PR_SET_PDEATHSIG), so a killed sweep leaves
/// no orphan still writing into a run directory that the next sweep is about to clean.

/// A child can also be a fork of the sweep that calls the command line's entry point directly,
/// without exec: loading LibTorch and running its static initialisers again takes about 0.6 s
/// here, more than a whole BC or expert run, and a 750-run figure paid it 750 times. A fork needs
/// the libraries the sweep already loaded to be single-threaded (they read their thread counts
/// once, when loaded): see single_threaded_environment.

#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

namespace ilpo::sweep {

/// What a forked child runs: the command line's entry point on `args` (without argv[0]),
/// returning the exit status.
using InProcessCommand = std::function<int(const std::vector<std::string>& args)>;

/// Starts `args` as a child: a fork that calls `in_process` when it is set, otherwise a fresh
/// exec of this binary. Either way the child's output goes to `log_path`.
pid_t start_child(const std::vector<std::string>& args, const std::string& log_path,
                  const InProcessCommand& in_process = {});

/// Whether this process started with OMP_NUM_THREADS, OPENBLAS_NUM_THREADS and MKL_NUM_THREADS
/// all 1, which forked children need.
bool single_threaded_environment();

/// Replaces this process with itself, same arguments, with those variables set to 1 (and
/// returns only if that fails): how `ilpo sweep` gets a single-threaded environment to fork
/// its runs from.
void reexec_single_threaded();

/// How a child ended, from waitpid's status.
struct ChildExit {
  int exit_code = -1;  ///< -1 when killed by a signal
  int signal = 0;
};
ChildExit decode_wait_status(int status);

}  // namespace ilpo::sweep

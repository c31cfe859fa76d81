#include "experiments/runner/interrupt.h"

#include <signal.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>

namespace ilpo::runner {

namespace {

// Written only by the handler (and by install, before any signal can arrive); read by polling.
volatile std::sig_atomic_t g_pending_signal = 0;
// Set once, before the handlers: whether the parent passes signals on (kParentForwardsSignals).
volatile std::sig_atomic_t g_parent_forwards = 0;

extern "C" void on_interrupt_signal(int signal_number, siginfo_t* info, void*) {
  if (g_pending_signal != 0) {
    // The same request passed on by the parent (a sweep forwards what it receives, and Ctrl-C
    // or a batch system's SIGTERM may already have reached this process directly): one request.
    if (g_parent_forwards && info != nullptr && info->si_code == SI_USER &&
        info->si_pid == ::getppid())
      return;
    // A second request: the run ignored the first (a long phase with no poll point). Leave at
    // once with the status of the signal that asked; run.json still says running, which a
    // re-run treats as an unfinished run to resume.
    ::_exit(128 + signal_number);
  }
  g_pending_signal = signal_number;
}

}  // namespace

Interrupted::Interrupted(int signal_number)
    : std::runtime_error("interrupted by " + signal_name(signal_number)),
      signal_number_(signal_number) {}

void install_interrupt_handlers() {
  g_pending_signal = 0;
  g_parent_forwards = std::getenv(kParentForwardsSignals) != nullptr;
  struct sigaction action {};
  action.sa_sigaction = on_interrupt_signal;
  sigemptyset(&action.sa_mask);
  // SA_RESTART: a signal never makes a write or read of the run's files fail with EINTR.
  action.sa_flags = SA_RESTART | SA_SIGINFO;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int pending_interrupt() {
  return static_cast<int>(g_pending_signal);
}

void throw_if_interrupted() {
  if (const int signal_number = pending_interrupt()) throw Interrupted(signal_number);
}

std::string signal_name(int signal_number) {
  if (signal_number == SIGINT) return "SIGINT";
  if (signal_number == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal_number);
}

}  // namespace ilpo::runner

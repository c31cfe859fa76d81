#include "experiments/runner/interrupt.h"

#include <signal.h>

#include <csignal>

namespace ilpo::runner {

namespace {

// Written only by the handler (and by install, before any signal can arrive); read by polling.
volatile std::sig_atomic_t g_pending_signal = 0;

extern "C" void on_interrupt_signal(int signal_number) {
  if (g_pending_signal != 0) {
    // The run ignored the first request (a long phase with no poll point): give up politely.
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
    return;
  }
  g_pending_signal = signal_number;
}

}  // namespace

Interrupted::Interrupted(int signal_number)
    : std::runtime_error("interrupted by " + signal_name(signal_number)),
      signal_number_(signal_number) {}

void install_interrupt_handlers() {
  g_pending_signal = 0;
  struct sigaction action {};
  action.sa_handler = on_interrupt_signal;
  sigemptyset(&action.sa_mask);
  // SA_RESTART: a signal never makes a write or read of the run's files fail with EINTR.
  action.sa_flags = SA_RESTART;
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

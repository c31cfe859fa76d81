#pragma once
/// Ctrl-C (SIGINT) and SIGTERM during a run. The handlers only set a flag (async-signal-safe);
/// the runner polls it at safe points (between interactions, between step-1 epochs, between
/// phases) and throws Interrupted there, so every file it leaves behind is complete. A second
/// signal of either kind, while the first is still pending, restores the default action and
/// re-raises it: a run stuck in a long phase can still be killed from the keyboard.

#include <stdexcept>
#include <string>

namespace ilpo::runner {

/// Thrown at a poll point after SIGINT or SIGTERM arrived.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal_number);
  int signal_number() const { return signal_number_; }
  /// The conventional exit status of a process stopped by the signal: 128 + its number
  /// (130 for SIGINT, 143 for SIGTERM).
  int exit_status() const { return 128 + signal_number_; }

 private:
  int signal_number_;
};

/// Installs the SIGINT and SIGTERM handlers (idempotent) and clears any pending signal.
void install_interrupt_handlers();

/// The signal received since install_interrupt_handlers, or 0.
int pending_interrupt();

/// Throws Interrupted when a signal is pending.
void throw_if_interrupted();

/// "SIGINT", "SIGTERM", or "signal N".
std::string signal_name(int signal_number);

}  // namespace ilpo::runner

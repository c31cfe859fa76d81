#pragma once
/// Ctrl-C (SIGINT) and SIGTERM during a run. The handlers only set a flag (async-signal-safe);
/// the runner polls it at safe points (between interactions, between step-1 epochs, between
/// phases) and throws Interrupted there, so every file it leaves behind is complete. A second
/// signal of either kind, while the first is still pending, ends the process at once with
/// 128 + the second signal's number (130 / 143, as a stop by the signal would report, but an
/// exit): a run stuck in a long phase can still be stopped from the keyboard. In a process
/// started with kParentForwardsSignals set, a second copy sent by the parent is the same
/// request and is ignored: `ilpo sweep` forwards what it receives to its runs, which Ctrl-C or
/// a batch system may have signalled already.

#include <stdexcept>
#include <string>

namespace ilpo::runner {

/// Set in a run's environment by a parent that forwards SIGINT / SIGTERM to it (`ilpo sweep`).
inline constexpr const char* kParentForwardsSignals = "ILPO_PARENT_FORWARDS_SIGNALS";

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

#pragma once
/// Where a run's wall time goes, by phase: what run.json's `phase_seconds` records and
/// scripts/profile_runs.py adds up over a sweep (docs/performance.md). The phases:
///   demonstrations     loading (or generating) the dataset
///   reference_returns  the random and expert episodes that anchor the score
///   offline            train_offline (ILPO's step 1, BC, LAPO's stage 1), joint training included
///   online             act_online, the env step and observe_online (the methods' online updates)
///   evaluation         the greedy evaluation episodes
///   writing            curves, summaries, run records and checkpoints
/// Each phase is timed by a scope (Scoped), so nested scopes must not name the same phase.

#include <chrono>
#include <map>
#include <string>

namespace ilpo::runner {

class PhaseTimes {
 public:
  /// Adds the time from its construction to its destruction to one phase.
  class Scoped {
   public:
    Scoped(PhaseTimes& times, const char* phase)
        : times_(times), phase_(phase), start_(std::chrono::steady_clock::now()) {}
    ~Scoped() {
      times_.seconds_[phase_] +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    Scoped(const Scoped&) = delete;
    Scoped& operator=(const Scoped&) = delete;

   private:
    PhaseTimes& times_;
    const char* phase_;
    std::chrono::steady_clock::time_point start_;
  };

  Scoped measure(const char* phase) { return Scoped(*this, phase); }
  const std::map<std::string, double>& seconds() const { return seconds_; }

 private:
  std::map<std::string, double> seconds_;
};

}  // namespace ilpo::runner

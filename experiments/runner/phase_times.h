#pragma once
/// Where a run's wall time goes, by phase: what run.json's `phase_seconds` records and
/// scripts/profile_runs.py adds up over a sweep (docs/performance.md). The phases:
///   demonstrations     loading (or generating) the dataset
///   reference_returns  the random and expert episodes that anchor the score
///   offline            train_offline (ILPO's step 1, BC, LAPO's stage 1), joint training included
///   online             act_online, the env step and observe_online (the methods' online updates)
///   evaluation         the greedy evaluation episodes
///   writing            curves, summaries, run records and checkpoints
/// Each phase is timed by a scope (Scoped); scopes must not nest, or the outer one would count the
/// inner one's time again.

#include <array>
#include <chrono>
#include <map>
#include <string>

namespace ilpo::runner {

enum class Phase { Demonstrations, ReferenceReturns, Offline, Online, Evaluation, Writing };

class PhaseTimes {
 public:
  /// Adds the time from its construction to its destruction to one phase. Cheap enough for
  /// every interaction: two clock reads and an array index.
  class Scoped {
   public:
    Scoped(PhaseTimes& times, Phase phase)
        : times_(times), phase_(phase), start_(std::chrono::steady_clock::now()) {}
    ~Scoped() {
      times_.seconds_[static_cast<size_t>(phase_)] +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    Scoped(const Scoped&) = delete;
    Scoped& operator=(const Scoped&) = delete;

   private:
    PhaseTimes& times_;
    Phase phase_;
    std::chrono::steady_clock::time_point start_;
  };

  Scoped measure(Phase phase) { return Scoped(*this, phase); }
  /// Seconds by phase name (the names above), for run.json.
  std::map<std::string, double> seconds() const {
    static const char* const names[] = {"demonstrations", "reference_returns", "offline",
                                        "online",         "evaluation",        "writing"};
    std::map<std::string, double> out;
    for (size_t i = 0; i < seconds_.size(); ++i) out[names[i]] = seconds_[i];
    return out;
  }

 private:
  std::array<double, 6> seconds_{};
};

}  // namespace ilpo::runner

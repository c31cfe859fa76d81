#pragma once
/// One stderr line redrawn in place (at most ten times a second) with a bar, counts, rate and
/// ETA, for long phases of a command. When stderr is not a terminal it stays quiet until the
/// final update, which prints one summary line.

#include <chrono>
#include <cstdint>
#include <string>

namespace ilpo::runner {

class ProgressLine {
 public:
  /// `unit` names what is counted ("steps", "epochs", "interactions").
  ProgressLine(std::string label, int64_t target, std::string unit);
  /// `detail` is appended to the line (e.g. "122 episodes" or "return 500").
  void update(int64_t done, const std::string& detail = "", bool final = false);
  void finish(int64_t done, const std::string& detail = "") { update(done, detail, true); }

 private:
  using Clock = std::chrono::steady_clock;
  std::string label_, unit_;
  int64_t target_;
  bool live_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_{};
};

/// "m:ss" or "h:mm:ss".
std::string clock_text(double seconds);

}  // namespace ilpo::runner

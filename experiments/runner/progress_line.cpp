#include "experiments/runner/progress_line.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace ilpo::runner {

std::string clock_text(double seconds) {
  const auto s = static_cast<long>(seconds + 0.5);
  char text[32];
  if (s >= 3600)
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  return text;
}

ProgressLine::ProgressLine(std::string label, int64_t target, std::string unit)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      target_(std::max<int64_t>(1, target)),
      live_(::isatty(STDERR_FILENO) != 0) {}

void ProgressLine::update(int64_t done, const std::string& detail, bool final) {
  const auto now = Clock::now();
  if (!final && (!live_ || now - last_ < std::chrono::milliseconds(100))) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = std::min(1.0, static_cast<double>(done) / static_cast<double>(target_));
  constexpr int kWidth = 24;
  const int filled = static_cast<int>(fraction * kWidth);
  const std::string bar = std::string(filled, '#') + std::string(kWidth - filled, '.');
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const std::string eta = final      ? "done in " + clock_text(elapsed)
                          : done > 0 ? "ETA " + clock_text(elapsed * (1.0 - fraction) / fraction)
                                     : "ETA ?";
  // Live: return to the line start, redraw, clear what is left of the previous draw.
  std::fprintf(stderr, "%s%s [%s] %3d%% | %lld/%lld %s | %.1f/s | %s%s%s%s", live_ ? "\r" : "",
               label_.c_str(), bar.c_str(), static_cast<int>(100 * fraction),
               static_cast<long long>(done), static_cast<long long>(target_), unit_.c_str(), rate,
               detail.empty() ? "" : (detail + " | ").c_str(), eta.c_str(), live_ ? "\033[K" : "",
               final ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace ilpo::runner

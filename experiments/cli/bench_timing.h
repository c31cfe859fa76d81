#pragma once
/// How the `ilpo bench train` figures are timed: the median of several repetitions after one
/// warm-up (bench_train.cpp, bench_classifiers.cpp). No LibTorch here.

#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

namespace ilpo::cli {

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// Median over `reps` repetitions (after one warm-up) of the wall time of `calls` calls of `f`,
/// in microseconds per call.
inline double median_us_per_call(const std::function<void()>& f, int calls, int reps) {
  using Clock = std::chrono::steady_clock;
  std::vector<double> us;
  for (int r = -1; r < reps; ++r) {
    const auto start = Clock::now();
    for (int i = 0; i < calls; ++i) f();
    if (r >= 0)
      us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count() / calls);
  }
  return median(us);
}

}  // namespace ilpo::cli

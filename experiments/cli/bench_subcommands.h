#pragma once
/// The two `ilpo bench` subcommands (bench_envs.cpp, bench_train.cpp); bench_command.cpp wires
/// them to the command line. No LibTorch here.

#include <algorithm>
#include <string>
#include <vector>

namespace ilpo::cli {

/// `ilpo bench envs`: steps per second of every classic-control env and CoinRun, one env and
/// `num_envs` vectorised over `threads` workers, each figure measured for `seconds`.
void bench_envs(double seconds, int num_envs, int threads);

struct TrainBenchOptions {
  std::string json;   ///< where to write the records; empty: print only
  int threads = 1;    ///< LibTorch (and OpenBLAS) threads for every figure but the ensemble's
  int reps = 5;       ///< repetitions per figure after one warm-up
  int steps = 300;    ///< step-1 gradient steps (or step-2 interactions) per repetition
  int ensemble = 16;  ///< seeds of the ensemble figure; 0 skips it
  /// Which groups of figures: step1 (with the sgemm rates its bound uses), classifiers (BC's and
  /// BCO's updates), conv, online, ensemble.
  std::vector<std::string> only{"step1", "classifiers", "conv", "online", "ensemble"};
  bool wants(const std::string& group) const {
    return std::find(only.begin(), only.end(), group) != only.end();
  }
};

/// `ilpo bench train`: the speed of learning itself (step-1 gradient steps, step-2 interactions,
/// evaluation, the multi-seed ensemble), each figure the median of several repetitions after a
/// warm-up, optionally written as JSON records.
void bench_train(const TrainBenchOptions& options);

}  // namespace ilpo::cli

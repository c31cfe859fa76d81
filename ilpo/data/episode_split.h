#pragma once
/// Which episodes of a dataset go to training and which to validation, decided from the episode
/// count alone (no frames read), so streamed image training and in-memory vector training split
/// the same way. No LibTorch here.

#include <cstdint>
#include <vector>

namespace ilpo::data {

struct SplitOptions {
  /// Of the episodes (at least one episode when there are two or more and the fraction is > 0).
  double validation_fraction = 0.1;
  uint64_t seed = 0;  ///< which episodes go to validation
};

struct EpisodeSplit {
  std::vector<int64_t> train;       ///< ascending
  std::vector<int64_t> validation;  ///< ascending
};

/// Shuffles the episode indices with `seed` (Fisher-Yates driven by envs::Rng, so the split is
/// the same on every platform and torch's generator is untouched) and takes the first
/// round(fraction * episodes) of them, clamped to [1, episodes - 1], for validation; a fraction
/// of 0 or a single episode gives an empty validation set. Throws ilpo::InputError for a
/// fraction outside [0, 1).
EpisodeSplit split_episode_indices(int64_t episodes, const SplitOptions& options);

}  // namespace ilpo::data

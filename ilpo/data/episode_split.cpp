#include "ilpo/data/episode_split.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "base/input_error.h"
#include "envs/random.h"

namespace ilpo::data {

EpisodeSplit split_episode_indices(int64_t n, const SplitOptions& options) {
  if (!(options.validation_fraction >= 0.0 && options.validation_fraction < 1.0))
    throw InputError("validation_fraction must lie in [0, 1), got " +
                     std::to_string(options.validation_fraction));
  int64_t n_val = 0;
  if (options.validation_fraction > 0.0 && n >= 2)
    n_val = std::clamp<int64_t>(std::llround(options.validation_fraction * static_cast<double>(n)),
                                1, n - 1);
  std::vector<int64_t> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  envs::Rng rng(options.seed);
  for (int64_t i = n - 1; i > 0; --i)
    std::swap(order[static_cast<size_t>(i)],
              order[static_cast<size_t>(rng.uniform_int(static_cast<int>(i + 1)))]);
  EpisodeSplit split;
  split.validation.assign(order.begin(), order.begin() + n_val);
  split.train.assign(order.begin() + n_val, order.end());
  std::sort(split.validation.begin(), split.validation.end());
  std::sort(split.train.begin(), split.train.end());
  return split;
}

}  // namespace ilpo::data

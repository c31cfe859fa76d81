// The one file of ilpo/data that uses LibTorch (compiled into ilpo_core).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <string>

#include "base/input_error.h"
#include "envs/random.h"
#include "ilpo/data/image_frames.h"
#include "ilpo/data/transitions.h"

namespace ilpo::data {

namespace {

/// Copies rows [first, first + count) of an episode's observation buffer to `out`.
template <class T>
void copy_rows(const std::vector<T>& source, int64_t width, int64_t first, int64_t count, T* out) {
  std::memcpy(out, source.data() + first * width, static_cast<size_t>(count * width) * sizeof(T));
}

}  // namespace

Transitions to_transitions(const DemoDataset& dataset,
                           const std::vector<int64_t>& episode_indices) {
  const auto& episodes = dataset.episodes();
  const envs::ObservationSpace& space = dataset.metadata().env_spec.observation_space;
  const int64_t width = space.size();
  int64_t total = 0;
  for (int64_t i : episode_indices) {
    if (i < 0 || i >= static_cast<int64_t>(episodes.size()))
      throw std::out_of_range("to_transitions: episode index " + std::to_string(i) + " of " +
                              std::to_string(episodes.size()));
    total += episodes[static_cast<size_t>(i)].length();
  }

  Transitions out;
  out.actions = torch::empty({total}, torch::kInt64);
  out.rewards = torch::empty({total}, torch::kFloat32);
  auto* actions = out.actions.data_ptr<int64_t>();
  auto* rewards = out.rewards.data_ptr<float>();
  int64_t row = 0;
  for (int64_t i : episode_indices) {
    const Episode& ep = episodes[static_cast<size_t>(i)];
    for (int64_t t = 0; t < ep.length(); ++t, ++row) {
      actions[row] = ep.actions[static_cast<size_t>(t)];
      rewards[row] = static_cast<float>(ep.rewards[static_cast<size_t>(t)]);
    }
  }

  std::vector<int64_t> shape{total};
  shape.insert(shape.end(), space.shape.begin(), space.shape.end());
  if (space.dtype == envs::ObsDtype::Float32) {
    out.states = torch::empty(shape, torch::kFloat32);
    out.next_states = torch::empty(shape, torch::kFloat32);
    float* s = out.states.data_ptr<float>();
    float* n = out.next_states.data_ptr<float>();
    for (int64_t i : episode_indices) {
      const Episode& ep = episodes[static_cast<size_t>(i)];
      copy_rows(ep.observations, width, 0, ep.length(), s);
      copy_rows(ep.observations, width, 1, ep.length(), n);
      s += ep.length() * width;
      n += ep.length() * width;
    }
    return out;
  }

  // Images: decode each episode's HWC uint8 frames straight into N x C x H x W floats in [0, 1].
  const std::vector<int64_t> chw{total, space.shape[2], space.shape[0], space.shape[1]};
  out.states = torch::empty(chw, torch::kFloat32);
  out.next_states = torch::empty(chw, torch::kFloat32);
  const FrameShape frame{space.shape[0], space.shape[1], space.shape[2]};
  float* s = out.states.data_ptr<float>();
  float* n = out.next_states.data_ptr<float>();
  for (int64_t i : episode_indices) {
    const Episode& ep = episodes[static_cast<size_t>(i)];
    hwc_to_chw_unit(ep.pixels.data(), ep.length(), frame, s);
    hwc_to_chw_unit(ep.pixels.data() + width, ep.length(), frame, n);
    s += ep.length() * width;
    n += ep.length() * width;
  }
  return out;
}

Transitions to_transitions(const DemoDataset& dataset) {
  std::vector<int64_t> all(dataset.episodes().size());
  std::iota(all.begin(), all.end(), 0);
  return to_transitions(dataset, all);
}

TransitionSplit split_by_episode(const DemoDataset& dataset, const SplitOptions& options) {
  const EpisodeSplit split =
      split_episode_indices(static_cast<int64_t>(dataset.episodes().size()), options);
  return {to_transitions(dataset, split.train), to_transitions(dataset, split.validation)};
}

}  // namespace ilpo::data

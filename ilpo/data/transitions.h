#pragma once
/// Demonstrations as (s, s') tensors for training, split into train and validation by episode.

#include <torch/torch.h>

#include "ilpo/data/demo_dataset.h"
#include "ilpo/data/episode_split.h"

namespace ilpo::data {

/// N transitions. `states` and `next_states` are float32 N x obs_dims... (images: N x C x H x W,
/// scaled to [0, 1]); `actions` int64 N; `rewards` float32 N. Actions and rewards are there for
/// the baselines that may see them (BC) and for diagnostics; ILPO never reads them.
struct Transitions {
  torch::Tensor states;
  torch::Tensor next_states;
  torch::Tensor actions;
  torch::Tensor rewards;
  int64_t size() const { return states.defined() ? states.size(0) : 0; }
};

struct TransitionSplit {
  Transitions train;
  Transitions validation;
};

/// All transitions of the dataset, in episode order.
Transitions to_transitions(const DemoDataset& dataset);
/// Transitions of the chosen episodes only, in the given order (std::out_of_range for an index
/// that is not an episode). Row t of episode e is (obs_t, obs_{t+1}, action_t, reward_t).
Transitions to_transitions(const DemoDataset& dataset, const std::vector<int64_t>& episode_indices);
/// The transitions of split_episode_indices(episodes, options)'s two parts (see episode_split.h),
/// each in ascending episode order. Throws ilpo::InputError for a fraction outside [0, 1).
TransitionSplit split_by_episode(const DemoDataset& dataset, const SplitOptions& options);

}  // namespace ilpo::data

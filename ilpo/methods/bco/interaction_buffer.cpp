#include "ilpo/methods/bco/interaction_buffer.h"

#include <string>

#include <torch/torch.h>

#include "ilpo/methods/bc/bc_policy.h"

namespace ilpo::methods {

InteractionBuffer::InteractionBuffer(std::vector<int64_t> observation_shape)
    : shape_(std::move(observation_shape)), row_size_(observation_size(shape_)) {}

void InteractionBuffer::add(const std::vector<float>& state, int64_t action,
                            const std::vector<float>& next_state) {
  if (static_cast<int64_t>(state.size()) != row_size_ ||
      static_cast<int64_t>(next_state.size()) != row_size_)
    throw std::invalid_argument("interaction buffer: observation of " +
                                std::to_string(state.size()) + " values, expected " +
                                std::to_string(row_size_));
  states_.insert(states_.end(), state.begin(), state.end());
  next_states_.insert(next_states_.end(), next_state.begin(), next_state.end());
  actions_.push_back(action);
}

torch::Tensor InteractionBuffer::rows(const std::vector<float>& values, const torch::Device& device,
                                      int64_t begin) const {
  std::vector<int64_t> sizes{size() - begin};
  sizes.insert(sizes.end(), shape_.begin(), shape_.end());
  return torch::from_blob(const_cast<float*>(values.data()) + begin * row_size_, sizes,
                          torch::kFloat32)
      .to(device, /*non_blocking=*/false, /*copy=*/true);
}

torch::Tensor InteractionBuffer::states(const torch::Device& device, int64_t begin) const {
  return rows(states_, device, begin);
}

torch::Tensor InteractionBuffer::next_states(const torch::Device& device, int64_t begin) const {
  return rows(next_states_, device, begin);
}

torch::Tensor InteractionBuffer::actions(const torch::Device& device, int64_t begin) const {
  return torch::from_blob(const_cast<int64_t*>(actions_.data()) + begin, {size() - begin},
                          torch::kInt64)
      .to(device, /*non_blocking=*/false, /*copy=*/true);
}

}  // namespace ilpo::methods

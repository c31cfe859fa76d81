#pragma once
/// Every (s, a, s') BCO has experienced, kept on the host and turned into tensors when the
/// inverse model retrains (a few thousand rows at most, so a copy per retraining is cheap).

#include <cstdint>
#include <vector>

#include <torch/types.h>

namespace ilpo::methods {

class InteractionBuffer {
 public:
  explicit InteractionBuffer(std::vector<int64_t> observation_shape);

  /// Appends one transition; both observations hold one observation of the buffer's shape.
  void add(const std::vector<float>& state, int64_t action, const std::vector<float>& next_state);

  int64_t size() const { return static_cast<int64_t>(actions_.size()); }
  /// Rows [begin, size()) as tensors on `device`: states and next states float32
  /// N x observation_shape, actions int64 N.
  torch::Tensor states(const torch::Device& device, int64_t begin = 0) const;
  torch::Tensor next_states(const torch::Device& device, int64_t begin = 0) const;
  torch::Tensor actions(const torch::Device& device, int64_t begin = 0) const;

 private:
  torch::Tensor rows(const std::vector<float>& values, const torch::Device& device,
                     int64_t begin) const;
  std::vector<int64_t> shape_;
  int64_t row_size_ = 1;
  std::vector<float> states_, next_states_;
  std::vector<int64_t> actions_;
};

}  // namespace ilpo::methods

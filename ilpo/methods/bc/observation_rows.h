#pragma once
/// Observation rows as a tensor on the networks' device, for the baselines' act paths.

#include <cstdint>
#include <vector>

#include <torch/torch.h>

namespace ilpo::methods {

/// `values` holds `rows` observations of `shape`, back to back (a VectorEnv's layout). Copies.
inline torch::Tensor observation_rows(const std::vector<float>& values, int64_t rows,
                                      const std::vector<int64_t>& shape,
                                      const torch::Device& device) {
  std::vector<int64_t> sizes{rows};
  sizes.insert(sizes.end(), shape.begin(), shape.end());
  return torch::from_blob(const_cast<float*>(values.data()), sizes, torch::kFloat32)
      .to(device, /*non_blocking=*/false, /*copy=*/true);
}

}  // namespace ilpo::methods

#pragma once
/// Observations as the networks read them, one conversion for every method and for checkpoint
/// policies: vectors as N x D floats, images (stored H x W x C uint8) as N x C x H x W floats in
/// [0, 1], the layout the conv networks and the datasets' image tensors use; and the other way,
/// the networks' actions back into the environments' action list.

#include <cstdint>
#include <vector>

#include <torch/torch.h>

#include "envs/env.h"
#include "envs/env_spec.h"

namespace ilpo::common {

/// The shape of one observation as the networks read it: {D}, or {C, H, W} for images.
std::vector<int64_t> network_observation_shape(const envs::ObservationSpace& space);

/// `observations` holds `rows` observations of `space` back to back (a VectorEnv's layout, or
/// one env's observation with rows = 1). Copies into a new float tensor on `device`.
torch::Tensor observation_tensor(const envs::Observation& observations, int64_t rows,
                                 const envs::ObservationSpace& space, const torch::Device& device);
/// The same from raw memory: `rows` observations of `space`'s dtype (float32 or uint8) at
/// `data` (a saved policy acting on a caller's buffer, e.g. a numpy array).
torch::Tensor observation_tensor(const void* data, int64_t rows,
                                 const envs::ObservationSpace& space, const torch::Device& device);
/// Throws std::logic_error unless `observations` holds exactly `rows` observations of `space`.
void check_observation_rows(const envs::Observation& observations, int64_t rows,
                            const envs::ObservationSpace& space);

/// Writes `actions` (N int64 actions, on any device) into `out`, resized to N: what every
/// method's act_greedy hands back to the evaluation's VectorEnv.
void copy_actions(const torch::Tensor& actions, std::vector<int>& out);

}  // namespace ilpo::common

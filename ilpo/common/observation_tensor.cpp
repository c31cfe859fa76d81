#include "ilpo/common/observation_tensor.h"

#include <stdexcept>

#include "ilpo/data/image_frames.h"

namespace ilpo::common {

std::vector<int64_t> network_observation_shape(const envs::ObservationSpace& space) {
  if (space.dtype == envs::ObsDtype::UInt8)
    return {space.shape.at(2), space.shape.at(0), space.shape.at(1)};
  return space.shape;
}

void check_observation_rows(const envs::Observation& observations, int64_t rows,
                            const envs::ObservationSpace& space) {
  const auto expected = static_cast<size_t>(rows * space.size());
  const bool floats = space.dtype == envs::ObsDtype::Float32;
  const size_t held = floats ? observations.values.size() : observations.pixels.size();
  if (held != expected)
    throw std::logic_error("observation_tensor: " + std::to_string(held) +
                           (floats ? " values for " : " pixels for ") + std::to_string(rows) +
                           " observations");
}

torch::Tensor observation_tensor(const void* data, int64_t rows,
                                 const envs::ObservationSpace& space, const torch::Device& device) {
  std::vector<int64_t> sizes{rows};
  for (int64_t d : network_observation_shape(space)) sizes.push_back(d);
  if (space.dtype == envs::ObsDtype::Float32)
    return torch::from_blob(const_cast<void*>(data), sizes, torch::kFloat32)
        .to(device, /*non_blocking=*/false, /*copy=*/true);
  torch::Tensor chw = torch::empty(sizes, torch::kFloat32);
  const auto& hwc = space.shape;
  data::hwc_to_chw_unit(static_cast<const uint8_t*>(data), rows, {hwc[0], hwc[1], hwc[2]},
                        chw.data_ptr<float>());
  return chw.to(device);
}

torch::Tensor observation_tensor(const envs::Observation& observations, int64_t rows,
                                 const envs::ObservationSpace& space, const torch::Device& device) {
  check_observation_rows(observations, rows, space);
  const void* data = space.dtype == envs::ObsDtype::Float32
                         ? static_cast<const void*>(observations.values.data())
                         : static_cast<const void*>(observations.pixels.data());
  return observation_tensor(data, rows, space, device);
}

void copy_actions(const torch::Tensor& actions, std::vector<int>& out) {
  const torch::Tensor cpu = actions.to(torch::kCPU, torch::kInt64).contiguous();
  out.resize(static_cast<size_t>(cpu.numel()));
  const int64_t* p = cpu.data_ptr<int64_t>();
  for (size_t i = 0; i < out.size(); ++i) out[i] = static_cast<int>(p[i]);
}

}  // namespace ilpo::common

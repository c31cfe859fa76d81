#pragma once
/// What a method's policy loader hands SavedPolicy (saved_policy.h): its loaded networks as one
/// function from raw observation rows to greedy actions.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "ilpo/methods/saved_policy.h"

namespace ilpo::methods {

struct SavedPolicy::Network {
  /// Raw observations B x observation_shape, float, on `device` -> B int64 actions (any device).
  std::function<torch::Tensor(const torch::Tensor& raw_states)> greedy_actions;
  c10::Device device{c10::kCPU};
};

/// The SavedPolicy of a loaded network: `greedy_actions` as Network::greedy_actions, on the device
/// it was loaded onto.
inline std::unique_ptr<SavedPolicy> make_saved_policy(
    std::string method, std::string path, std::vector<int64_t> observation_shape,
    int64_t num_actions, const c10::Device& device,
    std::function<torch::Tensor(const torch::Tensor&)> greedy_actions) {
  auto network = std::make_unique<SavedPolicy::Network>();
  network->greedy_actions = std::move(greedy_actions);
  network->device = device;
  return std::make_unique<SavedPolicy>(std::move(method), std::move(path),
                                       std::move(observation_shape), static_cast<int>(num_actions),
                                       std::move(network));
}

/// The SavedPolicy of a network whose forward gives action logits from raw states and whose
/// options name observation_shape and num_actions (BC's and BCO's policies): a = argmax.
template <typename ModuleHolder>
std::unique_ptr<SavedPolicy> argmax_policy(std::string method, std::string path,
                                           ModuleHolder network, const c10::Device& device) {
  const auto& o = network->options();
  return make_saved_policy(
      std::move(method), std::move(path), o.observation_shape, o.num_actions, device,
      [network](const torch::Tensor& s) mutable { return network->forward(s).argmax(1); });
}

}  // namespace ilpo::methods

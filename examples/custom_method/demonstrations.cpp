#include "demonstrations.h"

#include "ilpo/data/transitions.h"

namespace line_walk {

namespace {
std::vector<float> to_vector(const torch::Tensor& tensor) {
  const torch::Tensor flat = tensor.to(torch::kFloat32).contiguous().reshape({-1});
  return {flat.data_ptr<float>(), flat.data_ptr<float>() + flat.numel()};
}
}  // namespace

DemonstratedTransitions training_transitions(const ilpo::data::TransitionSplit& split) {
  DemonstratedTransitions out;
  const auto& train = split.train;
  if (train.size() == 0) return out;
  out.dims = train.states.numel() / train.size();
  out.states = to_vector(train.states);
  out.next_states = to_vector(train.next_states);
  return out;
}

}  // namespace line_walk

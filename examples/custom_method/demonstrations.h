#pragma once
/// The training demonstrations as plain float vectors, so that the method's own code needs no
/// LibTorch: demonstrations.cpp is the only file of this example that includes it (the runner
/// hands demonstrations over as tensors, ilpo/data/transitions.h).

#include <cstdint>
#include <vector>

namespace ilpo::data {
struct TransitionSplit;
}

namespace line_walk {

/// N transitions (s, s') of D floats each, row-major: state i is states[i * D .. (i + 1) * D).
struct DemonstratedTransitions {
  int64_t dims = 0;
  std::vector<float> states;
  std::vector<float> next_states;
  int64_t size() const { return dims == 0 ? 0 : static_cast<int64_t>(states.size()) / dims; }
};

/// The training part of `split` (the runner's split by episode; the validation part is unused).
DemonstratedTransitions training_transitions(const ilpo::data::TransitionSplit& split);

}  // namespace line_walk

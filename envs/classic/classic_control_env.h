#pragma once
/// Shared plumbing of the classic-control tasks: an N-dimensional float64 state, a spec, an RNG,
/// and cloning. Each task adds only its physics (`reset_state`, `step_dynamics`, `observe`).

#include <array>
#include <memory>
#include <stdexcept>
#include <string>

#include "envs/env.h"
#include "envs/random.h"

namespace ilpo::envs {

template <class Derived, int N>
class ClassicControlEnv : public Env {
 public:
  static constexpr int kStateDims = N;
  using State = std::array<double, N>;

  const EnvSpec& spec() const override { return spec_; }
  bool has_state_vector() const override { return true; }
  std::vector<double> state_vector() const override { return {state_.begin(), state_.end()}; }
  std::unique_ptr<Env> clone() const override {
    return std::make_unique<Derived>(static_cast<const Derived&>(*this));
  }
  const State& state() const { return state_; }

 protected:
  explicit ClassicControlEnv(EnvSpec spec) : spec_(std::move(spec)) {}
  void seed(uint64_t seed) override { rng_.reseed(seed); }
  void load_state_vector(const std::vector<double>& state) override {
    if (state.size() != N)
      throw std::invalid_argument(spec_.name + ": state vector needs " + std::to_string(N) +
                                  " values, got " + std::to_string(state.size()));
    for (int i = 0; i < N; ++i) state_[i] = state[i];
  }

  EnvSpec spec_;
  Rng rng_;
  State state_{};
};

}  // namespace ilpo::envs

#pragma once
/// The environment interface every ilpo environment implements.
///
/// Conventions follow Gymnasium: `reset` starts an episode, `step` advances it and reports
/// termination (the task's own end) and truncation (the time limit) separately. The time limit is
/// enforced here, in the base class, so that every environment counts steps the same way.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "envs/env_spec.h"

namespace ilpo::envs {

/// One observation. Exactly one of the two buffers is used, as the spec's dtype says; the other
/// stays empty. Buffers are reused between steps, so stepping does not allocate.
struct Observation {
  std::vector<float> values;    ///< ObsDtype::Float32: a flat float vector
  std::vector<uint8_t> pixels;  ///< ObsDtype::UInt8: an HxWxC image, row-major
};

/// What one call to `Env::step` returns.
struct StepResult {
  Observation observation;
  double reward = 0.0;
  bool terminated = false;  ///< the task ended by its own condition (pole fell, goal reached)
  bool truncated = false;   ///< the time limit was hit without the task terminating
};

class Env {
 public:
  virtual ~Env() = default;

  virtual const EnvSpec& spec() const = 0;

  /// Starts an episode. With a seed the env's RNG is re-seeded first (same seed, same episode);
  /// without one the RNG continues its stream, as Gymnasium's `reset()` does.
  void reset(std::optional<uint64_t> seed, Observation& observation);
  Observation reset(std::optional<uint64_t> seed = std::nullopt);

  /// Advances one step. Calling it on an ended episode is an error (throws std::logic_error).
  void step(int action, StepResult& result);
  StepResult step(int action);

  /// Steps taken in the current episode.
  int elapsed_steps() const { return elapsed_steps_; }

  /// Full simulator state as float64 (for replaying reference trajectories). Environments whose
  /// state is not a flat vector return false from `has_state_vector`.
  virtual bool has_state_vector() const { return false; }
  virtual std::vector<double> state_vector() const;
  /// Sets the state and the elapsed step count (which drives the time limit); the episode is
  /// considered live afterwards.
  void set_state_vector(const std::vector<double>& state, int elapsed_steps);
  /// Writes the observation of the current state.
  virtual void observe(Observation& observation) const = 0;

  /// An independent copy with the same state and RNG position.
  virtual std::unique_ptr<Env> clone() const = 0;

 protected:
  /// Seeds the env's RNG; called by `reset` when a seed is given.
  virtual void seed(uint64_t seed) = 0;
  /// Draws the initial state from the env's reset distribution.
  virtual void reset_state() = 0;
  /// Advances the dynamics; fills reward and terminated (not truncated, not the observation).
  virtual void step_dynamics(int action, StepResult& result) = 0;
  virtual void load_state_vector(const std::vector<double>& state);

 private:
  int elapsed_steps_ = 0;
  bool episode_over_ = true;
};

}  // namespace ilpo::envs

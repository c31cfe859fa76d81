#pragma once
/// The immutable description of an environment: what it observes, what it accepts, how long an
/// episode may last. Networks and datasets size themselves from it.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace ilpo::envs {

enum class ObsDtype { Float32, UInt8 };

const char* to_string(ObsDtype dtype);
/// A shape for messages: "[64, 64, 3]".
std::string shape_text(const std::vector<int64_t>& shape);

struct ObservationSpace {
  ObsDtype dtype = ObsDtype::Float32;
  std::vector<int64_t> shape;  ///< {D} for vectors, {H, W, C} for images
  std::vector<float> low;      ///< per-element bounds for vectors (may be +-inf); empty for images
  std::vector<float> high;

  int64_t size() const;  ///< number of elements
};

struct EnvSpec {
  std::string name;  ///< registered id, e.g. "CartPole-v1"
  ObservationSpace observation_space;
  int num_actions = 0;  ///< actions are 0 .. num_actions-1
  int max_episode_steps = 0;
  std::optional<double> reward_threshold;  ///< the return at which the task counts as solved
  /// Raised whenever the env's observations change for the same parameters (a renderer fix), so
  /// that the runner's demonstration cache, which keys on it above 0, regenerates its datasets
  /// instead of reusing ones recorded with the old observations.
  int observation_revision = 0;
};

/// One line, e.g. "CartPole-v1 obs float32[4] actions 2 max_steps 500 solved_at 475".
std::string describe(const EnvSpec& spec);

}  // namespace ilpo::envs

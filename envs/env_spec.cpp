#include "envs/env_spec.h"

#include <sstream>

namespace ilpo::envs {

const char* to_string(ObsDtype dtype) {
  return dtype == ObsDtype::Float32 ? "float32" : "uint8";
}

int64_t ObservationSpace::size() const {
  int64_t n = 1;
  for (int64_t d : shape) n *= d;
  return n;
}

std::string shape_text(const std::vector<int64_t>& shape) {
  std::string text = "[";
  for (size_t i = 0; i < shape.size(); ++i) text += (i ? ", " : "") + std::to_string(shape[i]);
  return text + "]";
}

std::string describe(const EnvSpec& spec) {
  std::ostringstream out;
  out << spec.name << " obs " << to_string(spec.observation_space.dtype) << "[";
  for (size_t i = 0; i < spec.observation_space.shape.size(); ++i)
    out << (i ? "x" : "") << spec.observation_space.shape[i];
  out << "] actions " << spec.num_actions << " max_steps " << spec.max_episode_steps;
  if (spec.reward_threshold) out << " solved_at " << *spec.reward_threshold;
  return out.str();
}

}  // namespace ilpo::envs

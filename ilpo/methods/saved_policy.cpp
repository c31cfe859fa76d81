#include "ilpo/methods/saved_policy.h"

#include <filesystem>

#include "base/input_error.h"
#include "base/missing_file_error.h"
#include "ilpo/checkpoint/checkpoint_format.h"
#include "ilpo/checkpoint/checkpoint_path.h"
#include "ilpo/common/observation_tensor.h"
#include "ilpo/methods/method_registry.h"
#include "ilpo/methods/saved_policy_network.h"

namespace ilpo::methods {
namespace {

/// The env-side space of observations the networks read as `shape`: images are stored as
/// H x W x C bytes and read as C x H x W (common::network_observation_shape, inverted).
envs::ObservationSpace env_space_for(const std::vector<int64_t>& shape) {
  envs::ObservationSpace space;
  if (shape.size() == 3) {
    space.dtype = envs::ObsDtype::UInt8;
    space.shape = {shape[1], shape[2], shape[0]};
  } else {
    space.shape = shape;
  }
  return space;
}

std::string join_names(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

/// The one registered policy file in the seed directory `dir`.
std::string policy_file_in(const std::string& dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> looked_for, found;
  for (const MethodRegistration& r : method_registry().registrations()) {
    if (r.policy_file.empty()) continue;
    looked_for.push_back(r.policy_file);
    std::error_code ec;
    if (fs::is_regular_file(fs::path(dir) / r.policy_file, ec)) found.push_back(r.policy_file);
  }
  if (found.empty())
    throw MissingFileError(dir + ": no saved policy here (looked for " + join_names(looked_for) +
                           ")");
  if (found.size() > 1)
    throw InputError(dir + ": several saved policies (" + join_names(found) + "); name the file");
  return found.front();
}

}  // namespace

SavedPolicy::SavedPolicy(std::string method, std::string path,
                         std::vector<int64_t> observation_shape, int num_actions,
                         std::unique_ptr<Network> network)
    : method_(std::move(method)),
      path_(std::move(path)),
      observation_space_(env_space_for(observation_shape)),
      num_actions_(num_actions),
      network_(std::move(network)) {}

SavedPolicy::~SavedPolicy() = default;

void SavedPolicy::check_fits(const envs::EnvSpec& spec) const {
  const envs::ObservationSpace& env = spec.observation_space;
  if (env.dtype != observation_space_.dtype || env.shape != observation_space_.shape)
    throw InputError(path_ + ": checkpoint does not fit " + spec.name + "'s observations (" +
                     method_ + " policy of " + envs::to_string(observation_space_.dtype) +
                     envs::shape_text(observation_space_.shape) + ", " + spec.name + " gives " +
                     envs::to_string(env.dtype) + envs::shape_text(env.shape) + ")");
  if (spec.num_actions != num_actions_)
    throw InputError(path_ + ": checkpoint has " + std::to_string(num_actions_) + " actions, " +
                     spec.name + " has " + std::to_string(spec.num_actions));
}

void SavedPolicy::act(const void* data, int64_t rows, std::vector<int>& actions) {
  torch::NoGradGuard no_grad;
  const torch::Tensor states =
      common::observation_tensor(data, rows, observation_space_, network_->device);
  common::copy_actions(network_->greedy_actions(states), actions);
}

void SavedPolicy::act(const envs::Observation& observations, int64_t rows,
                      std::vector<int>& actions) {
  common::check_observation_rows(observations, rows, observation_space_);
  act(observation_space_.dtype == envs::ObsDtype::Float32
          ? static_cast<const void*>(observations.values.data())
          : static_cast<const void*>(observations.pixels.data()),
      rows, actions);
}

int SavedPolicy::act_online(const envs::Env&, const envs::Observation& observation) {
  std::vector<int> action;
  act(observation, 1, action);
  return action.front();
}

void SavedPolicy::act_greedy(envs::VectorEnv& envs, std::vector<int>& actions) {
  act(envs.observations(), envs.size(), actions);
}

std::unique_ptr<SavedPolicy> load_policy(const std::string& given, const std::string& device) {
  std::error_code ec;
  const std::string path = checkpoint::checkpoint_path(
      given, std::filesystem::is_directory(given, ec) ? policy_file_in(given) : "");
  const std::string tag = checkpoint::reading(path, [&] {
    torch::serialize::InputArchive archive = checkpoint::load_archive_file(path);
    return checkpoint::format_tag(archive);
  });
  std::vector<std::string> formats;
  for (const MethodRegistration& r : method_registry().registrations()) {
    if (r.policy_format.empty() || !r.load_policy) continue;
    if (r.policy_format == tag) return r.load_policy(path, device);
    formats.push_back(r.policy_format);
  }
  if (tag.empty())
    throw InputError(path + ": not a saved ilpo policy (no format tag; bc, bco and lapo " +
                     "checkpoints of builds before 2026-12-19 had none: train them again)");
  throw InputError(path + ": checkpoint format '" + tag + "' holds no policy (policies are " +
                   join_names(formats) + ")");
}

}  // namespace ilpo::methods

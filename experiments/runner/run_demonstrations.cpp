#include "experiments/runner/run_demonstrations.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <string>
#include <vector>

#include "base/input_error.h"
#include "envs/registry.h"
#include "experiments/runner/dataset_memo.h"
#include "experiments/runner/demo_cache.h"
#include "ilpo/data/demo_dataset.h"
#include "ilpo/data/episode_split.h"
#include "ilpo/data/image_batch_stream.h"
#include "ilpo/data/image_subset.h"
#include "ilpo/data/metadata_json.h"

namespace ilpo::runner {
namespace {

/// A dataset recorded on the config's env by name but with other spaces (edited metadata, another
/// version of the env) would reach the networks with rows of the wrong size.
bool same_spaces(const envs::EnvSpec& a, const envs::EnvSpec& b) {
  return a.observation_space.shape == b.observation_space.shape &&
         a.observation_space.dtype == b.observation_space.dtype && a.num_actions == b.num_actions;
}

std::string spaces_text(const envs::EnvSpec& spec) {
  return std::string(envs::to_string(spec.observation_space.dtype)) + " " +
         envs::shape_text(spec.observation_space.shape) + ", " + std::to_string(spec.num_actions) +
         " actions";
}

/// A dataset without env_spec (Minari writes none for one made from buffers alone) cannot say
/// which environment recorded it: the config's env is trusted when its spaces match, else the
/// error names the registered environments (with their default parameters) that would.
void require_env_for_unnamed(const std::string& dataset_dir, const envs::EnvSpec& recorded,
                             const envs::EnvSpec& env) {
  if (same_spaces(recorded, env)) {
    spdlog::warn("{}: metadata.json has no env_spec; the config's env {} has its spaces ({})",
                 dataset_dir, env.name, spaces_text(env));
    return;
  }
  std::vector<std::string> matches;
  for (const std::string& name : envs::env_registry().names())
    if (same_spaces(recorded, envs::make_env(name)->spec()))
      matches.push_back("--set env.name=" + name);
  std::string advice = "no registered environment has these spaces (ilpo envs list)";
  if (!matches.empty()) {
    advice = "give " + matches[0];
    for (size_t i = 1; i < matches.size(); ++i) advice += " or " + matches[i];
  }
  throw InputError(dataset_dir + "/data/metadata.json: no env_spec says which environment " +
                   "recorded it, and its spaces (" + spaces_text(recorded) + ") are not " +
                   env.name + "'s (" + spaces_text(env) + "): " + advice);
}

void require_same_env(const std::string& dataset_dir, const envs::EnvSpec& recorded,
                      const envs::EnvSpec& env) {
  if (recorded.name.empty()) return require_env_for_unnamed(dataset_dir, recorded, env);
  if (recorded.name != env.name)
    throw InputError(dataset_dir + ": dataset was recorded on " + recorded.name +
                     ", the config's env is " + env.name);
  const auto& a = recorded.observation_space;
  const auto& b = env.observation_space;
  if (a.shape != b.shape || a.dtype != b.dtype)
    throw InputError(dataset_dir + ": dataset observations are " + envs::to_string(a.dtype) + " " +
                     envs::shape_text(a.shape) + ", " + env.name + " observes " +
                     envs::to_string(b.dtype) + " " + envs::shape_text(b.shape));
  if (recorded.num_actions != env.num_actions)
    throw InputError(dataset_dir + ": dataset has " + std::to_string(recorded.num_actions) +
                     " actions, " + env.name + " has " + std::to_string(env.num_actions));
}

/// Methods that ask for it (ILPO's step 1) stream image demonstrations from the file; the
/// others train from memory.
bool streams_step1(const config::ExperimentConfig& config, const envs::EnvSpec& spec) {
  return config.registration->streams_images &&
         spec.observation_space.dtype == envs::ObsDtype::UInt8;
}

}  // namespace

RunDemonstrations load_run_demonstrations(const config::ExperimentConfig& config,
                                          const envs::EnvSpec& spec) {
  RunDemonstrations demos;
  demos.dataset_dir = resolve_demonstrations(config);
  const data::SplitOptions split{config.demos.validation_fraction, config.demos.seed};
  data::DatasetMetadata metadata;
  if (streams_step1(config, spec)) {
    metadata = data::read_metadata_file(demos.dataset_dir + "/data/metadata.json");
    require_same_env(demos.dataset_dir, metadata.env_spec, spec);
    const data::EpisodeSplit episodes = data::split_episode_indices(metadata.total_episodes, split);
    {
      // Reads the training episodes' lengths and actions (no frames): a missing or damaged
      // episode is found now rather than after step 1 has started writing results.
      data::ImageBatchStreamOptions check;
      check.dataset_dir = demos.dataset_dir;
      check.episodes = episodes.train;
      check.epochs = 0;
      data::ImageBatchStream stream(check);
    }
    const auto& s = spec.observation_space.shape;
    const int64_t pair_bytes =
        2 * s.at(0) * s.at(1) * s.at(2) * static_cast<int64_t>(sizeof(float));
    const int64_t rows = std::max<int64_t>(1, kStreamedValidationBytes / pair_bytes);
    if (!episodes.validation.empty())
      demos.split.validation = data::load_image_transitions(demos.dataset_dir, episodes.validation,
                                                            rows, config.demos.seed);
    demos.streamed = true;
    demos.streamed_train_episodes = episodes.train;
  } else {
    const auto dataset = memoized_dataset(demos.dataset_dir);
    metadata = dataset->metadata();
    require_same_env(demos.dataset_dir, metadata.env_spec, spec);
    demos.split = data::split_by_episode(*dataset, split);
  }
  demos.dataset_id = metadata.provenance.dataset_id;
  demos.expert_clean_return = metadata.provenance.expert_clean_return;
  return demos;
}

void preload_run_demonstrations(const config::ExperimentConfig& config) {
  if (!config.uses_demonstrations()) return;
  const std::string dir = resolve_demonstrations(config);
  const envs::EnvSpec spec = envs::make_env(config.env.name, config.env.params)->spec();
  if (!streams_step1(config, spec)) memoized_dataset(dir);
  memoized_checksum(dir);
}

}  // namespace ilpo::runner

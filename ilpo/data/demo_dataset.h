#pragma once
/// Demonstration datasets in the Minari layout, read into memory (no LibTorch here).
///
/// DATASET_DIR/data/main_data.hdf5 holds one group `episode_{i}` per episode with
/// `observations` (T+1 rows), `actions`, `rewards`, `terminations`, `truncations` (T rows);
/// DATASET_DIR/data/metadata.json holds the counts, spaces, env spec and provenance.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "envs/env_params.h"
#include "envs/env_spec.h"

namespace ilpo::data {

/// Where a dataset came from; written to metadata.json and read back.
struct DatasetProvenance {
  /// Minari's form "namespace/name-vN", e.g. "ilpo/cartpole-scripted-noise25-seed0-v0" (see
  /// collect.h); datasets written before 2026-12 have "ilpo/CartPole-v1/scripted-noise0.25-seed0".
  std::string dataset_id;
  std::string env_name;
  envs::EnvParams env_params;  ///< as given to `ilpo collect` (max_episode_steps included)
  std::string expert;          ///< e.g. "scripted"
  double noise = 0.0;          ///< probability that a uniformly random action replaced the expert's
  uint64_t seed = 0;
  std::optional<double> expert_clean_return;  ///< mean return of the noise-free expert, if measured
  int clean_episodes = 0;                     ///< how many episodes expert_clean_return averages
  /// Mean return of uniformly random actions, if measured; with expert_clean_return it gives
  /// Minari's ref_min_score / ref_max_score.
  std::optional<double> random_return;
  int random_episodes = 0;
  /// Minari's descriptive fields (written at the top level of metadata.json).
  std::vector<std::string> authors;
  std::string algorithm_name;
  std::string code_permalink;
  std::string description;
  /// Set by DatasetWriter::finish (whatever the caller put there) and read back by load.
  std::string ilpo_version;
  std::string created;  ///< UTC, ISO 8601, e.g. "2024-05-01T12:00:00Z"
};

struct DatasetMetadata {
  DatasetProvenance provenance;
  /// Observation space, action count, limits. `name` is empty when metadata.json has no env_spec
  /// (Minari writes none for a dataset made from buffers without an environment).
  envs::EnvSpec env_spec;
  /// The observation dtype metadata.json declares: "float32", "uint8", or a float type that is
  /// converted to float32 on reading ("float64", "float16").
  std::string stored_observation_dtype = "float32";
  int64_t total_episodes = 0;
  int64_t total_steps = 0;
};

/// One episode. For float observations `observations` holds (T+1) x obs_size values and `pixels`
/// is empty; for image observations it is the other way round.
struct Episode {
  std::vector<float> observations;
  std::vector<uint8_t> pixels;
  std::vector<int64_t> actions;       ///< T
  std::vector<double> rewards;        ///< T
  std::vector<uint8_t> terminations;  ///< T, 0 or 1
  std::vector<uint8_t> truncations;   ///< T, 0 or 1
  int64_t length() const { return static_cast<int64_t>(actions.size()); }
  double total_reward() const;
};

class DemoDataset {
 public:
  /// Reads and validates a whole dataset. Throws ilpo::InputError naming the file and what is
  /// wrong (missing file or group, truncated HDF5, shapes or dtypes that disagree with the
  /// metadata, NaN or inf observations, zero-length episodes, mismatched row counts,
  /// total_episodes / total_steps that disagree with the file, actions outside the action space,
  /// flags other than 0/1); the message is one line, "FILE: what".
  ///
  /// Storage types accepted (as h5py writes them from numpy): observations of any float type
  /// for float32 spaces (converted; values beyond float32 count as inf) and exactly uint8 for
  /// image spaces; actions of any integer type; rewards of any float or integer type;
  /// terminations/truncations as h5py's bool enum or any integer type holding 0 and 1. Extra
  /// datasets (infos) and attributes (seed, options) are ignored; `id` and `total_steps`
  /// attributes, where present, must agree with the data.
  static DemoDataset load(const std::string& dataset_dir);

  const DatasetMetadata& metadata() const { return metadata_; }
  const std::vector<Episode>& episodes() const { return episodes_; }
  int64_t observation_size() const { return metadata_.env_spec.observation_space.size(); }

 private:
  DatasetMetadata metadata_;
  std::vector<Episode> episodes_;
};

}  // namespace ilpo::data

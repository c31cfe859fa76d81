#pragma once
/// DATASET_DIR/data/metadata.json in Minari's layout, read and written with nlohmann_json.
/// docs/datasets.md describes the format for users; this is the short form.
///
/// Written form: the keys Minari's own reader needs (MinariStorage.read, MinariDataset), then
/// ilpo's provenance:
///
///     {
///       "total_episodes": 12, "total_steps": 5012, "data_format": "hdf5",
///       "jpeg_encoding": false,
///       "observation_space": "{\"type\": \"Box\", \"dtype\": \"float32\", \"shape\": [4], ...}",
///       "action_space": "{\"type\": \"Discrete\", \"dtype\": \"int64\", \"start\": 0, \"n\": 2}",
///       "env_spec": "{\"id\": \"CartPole-v1\", \"entry_point\":
///                    \"gymnasium.envs.classic_control.cartpole:CartPoleEnv\", ...}",
///       "dataset_id": "ilpo/cartpole-scripted-noise25-seed0-v0", "minari_version": "0.5.3",
///       "author": ["ilpo"], "algorithm_name": "...", "code_permalink": "...", "description":
///       "...", "ref_min_score": 22.1, "ref_max_score": 500.0, "num_episodes_average_score": 20,
///       "provenance": {"env_name": ..., "env_params": {...}, "expert": "scripted", "noise": 0.25,
///                      "seed": 0, "expert_clean_return": 500.0, "clean_episodes": 20,
///                      "random_return": 22.1, "random_episodes": 20, "ilpo_version": "0.1.0",
///                      "created": "2024-05-01T12:00:00Z"}
///     }
///
/// As in Minari, the two spaces and the env spec are JSON documents stored as strings (Minari's
/// reader asserts that they are strings), written as Python's json.dumps writes them: bare
/// `Infinity` / `-Infinity`, ", " and ": " separators. Box bounds are full nested lists of the
/// space's shape (Minari builds them with np.array(list, dtype), and Gymnasium's Box refuses
/// bounds of another shape): images are uint8 Box with every low 0 and every high 255. The env
/// spec has exactly the fields of Gymnasium's EnvSpec.to_json. For the environments whose
/// dynamics are Gymnasium's (CartPole-v0/v1, Acrobot-v1, MountainCar-v0) it names Gymnasium's
/// entry point with typed kwargs, so that Minari's recover_environment() builds Gymnasium's own
/// environment; other environments (CoinRun), and settings Gymnasium's constructor cannot take
/// (Acrobot's dynamics=nips), name "ilpo:ENV", which no Python imports. kwargs never hold
/// max_episode_steps: the resolved time limit is env_spec.max_episode_steps. ref_min_score and
/// ref_max_score (the random and the clean expert's mean returns) are written when both were
/// measured. provenance.env_params keeps the parameters as given to `ilpo collect` (strings,
/// max_episode_steps included).
///
/// The reader is more lenient than the writer, and reads every form ilpo wrote before
/// (dataset ids like "ilpo/CartPole-v1/scripted-noise0.25-seed0", "ilpo:" entry points, string
/// kwargs, scalar image bounds, no minari_version): spaces and env spec may be strings or
/// objects; bounds may be numbers, nested lists, scalars, or strings "inf"/"Infinity"/"-inf"/
/// "-Infinity" (image bounds are not checked); "provenance", "dataset_id" and "env_spec" are
/// optional (without env_spec the env name is empty). total_episodes, total_steps,
/// observation_space and action_space are required. Box float32, float64 and float16 (read as
/// float32; DatasetMetadata::stored_observation_dtype says which) of any rank and Box uint8
/// (H, W, C) observations and Discrete actions starting at 0 are supported. Without ilpo's
/// provenance, ref_max_score / ref_min_score give expert_clean_return / random_return.

#include <string>

#include "ilpo/data/demo_dataset.h"

namespace ilpo::data {

/// The ilpo version recorded in provenance (ILPO_VERSION_STRING when the build defines it).
std::string ilpo_version();

/// The Minari dataset-format version written as minari_version: the Minari release whose reader
/// the format was checked against (Minari 0.5.3 accepts 0.4.0 to 0.5.3).
inline constexpr const char* kMinariFormatVersion = "0.5.3";

/// Appended to the error for image observations stored other than as raw (T+1, H, W, C) uint8.
inline constexpr const char* kJpegFramesHint =
    " (JPEG-encoded frames? Minari encodes image observations by default; ilpo reads raw frames: "
    "write the dataset with jpeg_encoding=False)";

/// entry_point prefix of environments that only ilpo provides ("ilpo:CoinRun").
inline constexpr const char* kIlpoEntryPointPrefix = "ilpo:";

/// True when Minari's parse_dataset_id accepts `id`: "(namespace/)name-vN", where namespace and
/// name hold letters, digits, '-' and '_' (the namespace also '/'), and the version is required.
bool is_minari_dataset_id(const std::string& id);

/// `text` lower-cased, with every character Minari's ids do not allow replaced by '-'; with
/// `drop_version` a trailing "-vN" is removed first ("CartPole-v1" -> "cartpole").
std::string minari_id_part(const std::string& text, bool drop_version = false);

/// The metadata as the text of metadata.json.
std::string metadata_to_json(const DatasetMetadata& metadata);

/// Parses the text of metadata.json. Throws ilpo::InputError "SOURCE: what is wrong" (one line)
/// for malformed JSON, missing keys, wrong types and unsupported spaces.
DatasetMetadata metadata_from_json(const std::string& text, const std::string& source);

/// Writes `path` (throws ilpo::InputError naming it when it cannot be written).
void write_metadata_file(const std::string& path, const DatasetMetadata& metadata);

/// Reads and parses `path` (throws ilpo::InputError naming it when missing or malformed).
DatasetMetadata read_metadata_file(const std::string& path);

}  // namespace ilpo::data

#pragma once
/// DATASET_DIR/data/metadata.json in Minari's layout, read and written with nlohmann_json.
///
/// Written form (keys as Minari's MinariStorage writes them, so Minari's HDF5 storage can open
/// our datasets):
///
///     {
///       "dataset_id": "ilpo/CartPole-v1/scripted-noise0.25-seed0",
///       "total_episodes": 12, "total_steps": 5012, "data_format": "hdf5",
///       "observation_space": "{\"type\": \"Box\", \"dtype\": \"float32\", \"shape\": [4], ...}",
///       "action_space": "{\"type\": \"Discrete\", \"dtype\": \"int64\", \"start\": 0, \"n\": 2}",
///       "env_spec": "{\"id\": \"CartPole-v1\", \"max_episode_steps\": 500, \"kwargs\": {...},
///       ...}", "provenance": {"env_name": ..., "env_params": {...}, "expert": "scripted", "noise":
///       0.25,
///                      "seed": 0, "expert_clean_return": 500.0, "ilpo_version": "0.1.0",
///                      "created": "2024-05-01T12:00:00Z"}
///     }
///
/// As in Minari, the two spaces and the env spec are JSON documents stored as strings (Minari's
/// reader asserts that they are strings). Inside them infinite bounds are written as bare
/// `Infinity` / `-Infinity`, which is what Python's json module writes and reads. Float bounds
/// are flat lists of the observation's size; image spaces are uint8 Box with scalar bounds 0 and
/// 255 (Gymnasium broadcasts scalar bounds). The env spec has exactly the fields of Gymnasium's
/// EnvSpec.to_json; its kwargs are the env parameters, as strings.
///
/// The reader is more lenient than the writer: spaces and env spec may be strings or objects;
/// bounds may be numbers, nested lists, scalars, or strings "inf"/"Infinity"/"-inf"/"-Infinity";
/// "provenance" and "dataset_id" are optional. total_episodes, total_steps, observation_space,
/// action_space and env_spec (with "id") are required. Only Box float32 (any rank) and Box
/// uint8 (H, W, C) observations and Discrete actions starting at 0 are supported.

#include <string>

#include "ilpo/data/demo_dataset.h"

namespace ilpo::data {

/// The ilpo version recorded in provenance (ILPO_VERSION_STRING when the build defines it).
std::string ilpo_version();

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

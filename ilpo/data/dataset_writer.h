#pragma once
/// Streams episodes into a new dataset in the Minari layout (see demo_dataset.h).
///
/// Nothing appears at the destination until `finish`: the writer fills a temporary sibling
/// directory `DIR.partial-<pid>`, writes each episode's group to it as soon as `add_episode` is
/// called (the whole dataset is never held in memory), and `finish` writes metadata.json and
/// renames the temporary directory to DIR. When overwriting, the old DIR is replaced only then
/// (moved aside to `DIR.old-<pid>`, the new one renamed in, the old one deleted). A writer that
/// is destroyed unfinished (an exception, an early return) deletes its temporary directory. A
/// process killed by a signal leaves `DIR.partial-<pid>` behind, never a partial DIR.
///
/// Layout written: `episode_{i}` groups with attributes `id` and `total_steps` (int64) and the
/// datasets observations float32 (T+1, D) contiguous, or for images uint8 (T+1, H, W, C) in
/// chunks of one frame with deflate (gzip) level 4; actions int64 (T); rewards float64 (T);
/// terminations and truncations (T) as h5py stores numpy bool (an enum over int8, FALSE = 0,
/// TRUE = 1). metadata.json as described in metadata_json.h.

#include <cstdint>
#include <memory>
#include <string>

#include "envs/env_spec.h"
#include "ilpo/data/demo_dataset.h"

namespace ilpo::data {

class DatasetWriter {
 public:
  /// Prepares the temporary directory and the HDF5 file. Throws ilpo::InputError when
  /// `dataset_dir` exists and `overwrite` is false ("DIR exists; pass --overwrite"), when it
  /// exists but is not a directory that looks like a dataset (empty, or holding
  /// data/metadata.json or data/main_data.hdf5: other directories are never replaced), or when
  /// the parent cannot be created or written. Missing parent directories are created.
  DatasetWriter(std::string dataset_dir, const envs::EnvSpec& spec, bool overwrite);
  /// Deletes the temporary directory of an unfinished writer; never throws.
  ~DatasetWriter();
  DatasetWriter(const DatasetWriter&) = delete;
  DatasetWriter& operator=(const DatasetWriter&) = delete;

  /// Writes `episode` as group episode_{episodes()}. The episode must be consistent with the
  /// spec (std::invalid_argument otherwise: a caller's bug): T >= 1 actions in range, T rewards,
  /// T termination and truncation flags of 0 or 1, and T+1 finite observation rows (float
  /// observations) or T+1 frames (images). Throws ilpo::InputError when the disk write fails.
  void add_episode(const Episode& episode);

  /// Writes metadata.json (provenance as given, with ilpo_version and created filled in,
  /// env_name defaulting to the spec's name and dataset_id to "ilpo/NAME-v0"), closes the file
  /// and moves the dataset into place. Requires at least one episode (std::logic_error
  /// otherwise) and a dataset_id that is empty or of Minari's form (std::invalid_argument). Throws
  /// ilpo::InputError on I/O failure; the writer is finished (and cleans up) either way.
  void finish(const DatasetProvenance& provenance);

  int64_t episodes() const { return episodes_; }
  int64_t steps() const { return steps_; }
  const std::string& dataset_dir() const { return dataset_dir_; }
  /// The temporary directory being filled (empty once finished).
  const std::string& temp_dir() const { return temp_dir_; }

 private:
  struct File;
  void validate(const Episode& episode) const;
  void discard() noexcept;

  std::string dataset_dir_;  ///< as the caller spelled it, for messages
  std::string final_dir_;    ///< normalised absolute path
  std::string temp_dir_;
  bool replace_existing_ = false;
  envs::EnvSpec spec_;
  std::unique_ptr<File> file_;
  int64_t episodes_ = 0;
  int64_t steps_ = 0;
  bool finished_ = false;
};

}  // namespace ilpo::data

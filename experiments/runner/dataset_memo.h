#pragma once
/// Demonstration datasets read once per process. A sweep reads every dataset its runs load into
/// memory before it forks them (experiments/sweep/child_process.h), so each run finds the
/// dataset and its checksum already in memory instead of reading and hashing the file again,
/// which took 0.06-0.4 s a run. An entry is used only while the dataset's files keep the size
/// and modification time they had when it was read; otherwise they are read again.

#include <memory>
#include <string>

#include "ilpo/data/demo_dataset.h"

namespace ilpo::runner {

/// data::DemoDataset::load, remembered (throws what it throws, and remembers nothing then).
std::shared_ptr<const data::DemoDataset> memoized_dataset(const std::string& dataset_dir);

/// dataset_checksum (run_record.h), remembered the same way.
std::string memoized_checksum(const std::string& dataset_dir);

}  // namespace ilpo::runner

#pragma once
/// A bounded in-memory sample of an image dataset's transitions (for validation and diagnostics
/// when training streams the rest), read through data::ImageBatchStream.

#include <cstdint>
#include <string>
#include <vector>

#include "ilpo/data/transitions.h"

namespace ilpo::data {

/// At most `max_rows` transitions of `episodes` (empty: all) of the image dataset at
/// `dataset_dir`, a seed-determined sample when there are more, as float N x C x H x W in
/// [0, 1] with actions and (zero) rewards. Throws ilpo::InputError as ImageBatchStream does.
Transitions load_image_transitions(const std::string& dataset_dir,
                                   const std::vector<int64_t>& episodes, int64_t max_rows,
                                   uint64_t seed);

}  // namespace ilpo::data

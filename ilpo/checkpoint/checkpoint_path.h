#pragma once
/// Where the readers of a saved model (`ilpo eval`, `predictions`, `labels`, `envs render
/// --policy`, methods::load_policy) find it: the checkpoint file itself, or a run's seed_S
/// directory holding it. No LibTorch.

#include <string>

namespace ilpo::checkpoint {

/// `given` when it is a file; `given`/`file_in_seed_dir` when it is a directory. Throws
/// ilpo::MissingFileError naming the path when there is no such file, ilpo::InputError when it
/// cannot be looked at (a link loop, no permission).
std::string checkpoint_path(const std::string& given, const std::string& file_in_seed_dir);

}  // namespace ilpo::checkpoint

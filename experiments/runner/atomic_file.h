#pragma once
/// Writes a file so that readers never see half of it: the text goes to a temporary sibling,
/// is flushed and fsync'ed, and is renamed over the destination. Throws ilpo::InputError naming
/// the path when it cannot be written (missing directory, no permission, disk full).

#include <string>

namespace ilpo::runner {

void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace ilpo::runner

#pragma once
/// Writes a file so that readers never see half of it: the text goes to a temporary sibling,
/// is flushed and fsync'ed, and is renamed over the destination. Throws ilpo::InputError naming
/// the path when it cannot be written (missing directory, no permission, disk full); every
/// system call's result is checked (write, fsync, close, rename), and a failed write leaves
/// neither the temporary file nor a changed destination behind.

#include <string>

namespace ilpo {

void write_file_atomically(const std::string& path, const std::string& contents);

/// Writes `contents` to `path` in place (creating or truncating it) with the same checks, for
/// targets that cannot be renamed over: devices, pipes (and /dev/full in the tests, which is how
/// a full disk is simulated). Throws ilpo::InputError naming `report_as` (default: the path).
void write_file_checked(const std::string& path, const std::string& contents,
                        const std::string& report_as = "");

}  // namespace ilpo

#include "base/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "base/input_error.h"

namespace ilpo {

void write_file_checked(const std::string& path, const std::string& contents,
                        const std::string& report_as) {
  const std::string& name = report_as.empty() ? path : report_as;
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(name + ": cannot write: " + std::strerror(errno));
  size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      throw InputError(name + ": write failed: " + std::strerror(err));
    }
    written += static_cast<size_t>(n);
  }
  // fsync reports the delayed write errors (a full disk on NFS, quota); EINVAL only says that
  // the target (a device or pipe) has nothing to synchronise.
  if (::fsync(fd) != 0 && errno != EINVAL) {
    const int err = errno;
    ::close(fd);
    throw InputError(name + ": write failed: " + std::strerror(err));
  }
  if (::close(fd) != 0) throw InputError(name + ": write failed: " + std::strerror(errno));
}

void write_file_atomically(const std::string& path, const std::string& contents) {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  try {
    write_file_checked(tmp, contents, path);
  } catch (...) {
    ::unlink(tmp.c_str());
    throw;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw InputError(path + ": cannot rename into place: " + std::strerror(err));
  }
}

}  // namespace ilpo

#pragma once
/// An exclusive flock() on a lock file, held for the object's lifetime. The descriptor is
/// close-on-exec, so child processes never inherit (and never prolong) a lock; the kernel drops
/// it when the holder dies, which is how `ilpo sweep status` tells a running run from a dead one.

#include <string>

namespace ilpo::data {

class FileLock {
 public:
  /// Holds nothing.
  FileLock() = default;
  /// Blocks until the lock is held.
  static FileLock acquire(const std::string& path);
  /// Returns a lock that does not hold (held() == false) when another process holds it.
  static FileLock try_acquire(const std::string& path);
  /// Whether some process holds the lock at this moment (never creates the file).
  static bool is_held_elsewhere(const std::string& path);

  FileLock(FileLock&& other) noexcept;
  FileLock& operator=(FileLock&& other) noexcept;
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  ~FileLock();

  bool held() const { return fd_ >= 0; }
  void release();

 private:
  explicit FileLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace ilpo::data

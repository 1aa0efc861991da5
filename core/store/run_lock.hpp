#pragma once

#include <filesystem>

namespace evocpg::store {

// One writer per directory (a run's, or a sweep's): an exclusive flock(2) on DIR/writer.lock,
// held for the lifetime of this object. The kernel releases it when the process ends, however
// it ends (a SIGKILL or a crash included), so a lock is never stale. The holder's pid and host
// are written into the file for the refusal's message. Readers never take it.
class RunLock {
 public:
  // Throws BadStoreError, naming the holder, when another process (or another RunLock of this
  // one) holds the lock, and when `directory` does not exist.
  explicit RunLock(const std::filesystem::path& directory);
  ~RunLock();
  RunLock(RunLock&& other) noexcept;
  RunLock& operator=(RunLock&& other) noexcept;
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

  static std::filesystem::path file(const std::filesystem::path& directory);
  // Whether a process holds the lock of `directory` now, told without taking it (a reader
  // that took it even for an instant could refuse a writer starting then) and without
  // writing anything: from the kernel's table of locks, /proc/locks. False when the
  // directory has no lock file.
  static bool held(const std::filesystem::path& directory);

 private:
  int descriptor_ = -1;
};

}  // namespace evocpg::store

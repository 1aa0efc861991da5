#pragma once

#include <sys/stat.h>

#include <filesystem>
#include <optional>

#include "core/store/sqlite_database.hpp"

namespace evocpg::store {

// A connection to a run directory's store that cannot change a byte of the directory, even
// while a run writes to it or after one was killed. SQLite's read-only mode alone would
// create -wal and -shm files beside a closed store and write into a killed run's -shm, so:
// - a live or killed run (a -wal holding frames, and a -shm): read-only with readonly_shm=1,
//   which reads the writer's -shm without writing it and, when no writer holds it, rebuilds
//   its index of the -wal in private memory;
// - a closed store (no -wal, or one without a frame): immutable=1, which takes no locks; a
//   writer that starts while it is read may change the file unseen, so
//   unchanged_since_open() says whether the read must be repeated;
// - a -wal holding frames without its -shm (left by a killed run whose -shm was removed): a
//   private copy of both files, which SQLite recovers as it would the original.
// Throws BadStoreError when the file cannot be read or is no SQLite store in WAL mode.
class ReadOnlyStore {
 public:
  explicit ReadOnlyStore(const std::filesystem::path& file);
  ~ReadOnlyStore();
  ReadOnlyStore(const ReadOnlyStore&) = delete;
  ReadOnlyStore& operator=(const ReadOnlyStore&) = delete;

  const sqlite::Database& database() const { return *database_; }
  // False when a writer may have changed the file while it was read without locks.
  bool unchanged_since_open() const;

 private:
  std::filesystem::path file_;
  std::optional<struct stat> unlocked_at_open_;  // the file when read without locks
  std::filesystem::path private_copy_;           // directory of the copy, when there is one
  std::optional<sqlite::Database> database_;
};

}  // namespace evocpg::store

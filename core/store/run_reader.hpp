#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/store/run_store.hpp"
#include "core/store/sqlite_database.hpp"
#include "core/store/store_contents.hpp"

namespace evocpg::store {

// Runs `read` on one consistent snapshot of a run directory's store (one read transaction)
// without changing a byte of the directory, even while a run writes to it. A store read
// without locks is read again, by calling `read` anew, when a writer touched it meanwhile, so
// `read` starts afresh each time (a file it writes, it writes from the start). Throws
// BadStoreError for a directory without a store that opens as one.
void read_run_snapshot(const std::filesystem::path& directory,
                       const std::function<void(const sqlite::Database&)>& read);

// The last `generations` of a run directory's store, read as read_recent_contents reads them:
// what `status`, `show` and a resume read, in time and memory that do not grow with the run.
RecentContents read_recent_generations(const std::filesystem::path& directory, int generations,
                                       StoredValues values = StoredValues::parsed);

// Reads a run directory's whole store (for the experiments, the sweeps' summaries and tests)
// in one snapshot, verified whole (see verify_store), and keeps it. The constructor throws
// BadStoreError for a directory without an intact store.
class RunReader {
 public:
  explicit RunReader(const std::filesystem::path& directory, FileCheck check = FileCheck::quick);

  const StoredRun& run() const { return contents_.head.run; }
  const RunSummary& summary() const { return contents_.head.summary; }
  // Every committed generation with its evaluations, in order; the optimiser's state as the
  // store holds it (StoreContents::generations).
  const std::vector<GenerationRecord>& history() const { return contents_.generations; }
  // The workers evaluator.verify quarantined, by generation.
  const std::vector<QuarantineRecord>& quarantines() const { return contents_.quarantines; }
  int schema_version() const { return contents_.head.schema_version; }
  bool checksums_verified() const { return contents_.head.checksums; }

 private:
  StoreContents contents_;
};

}  // namespace evocpg::store

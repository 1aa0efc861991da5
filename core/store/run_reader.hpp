#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/store/run_store.hpp"
#include "core/store/store_contents.hpp"

namespace evocpg::store {

// Reads a run directory's store (for show, export, check, resume and sweeps) without changing
// a byte of the directory, even while a run writes to it: everything in one read transaction,
// so one consistent snapshot, verified whole (see load_store_contents). The constructor throws
// BadStoreError for a directory without an intact store.
class RunReader {
 public:
  explicit RunReader(const std::filesystem::path& directory, FileCheck check = FileCheck::quick);

  const StoredRun& run() const { return contents_.run; }
  const RunSummary& summary() const { return contents_.summary; }
  // Every committed generation with its evaluations, in order.
  const std::vector<GenerationRecord>& history() const { return contents_.generations; }
  // The workers evaluator.verify quarantined, by generation.
  const std::vector<QuarantineRecord>& quarantines() const { return contents_.quarantines; }
  int schema_version() const { return contents_.schema_version; }
  bool checksums_verified() const { return contents_.checksums; }

 private:
  StoreContents contents_;
};

}  // namespace evocpg::store

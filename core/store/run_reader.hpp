#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/store/run_store.hpp"
#include "core/store/sqlite_database.hpp"

namespace evocpg::store {

// What a run store says about its run as a whole.
struct StoredRun {
  std::string config_hash;
  std::string config_yaml;    // the effective config, every key
  std::string config_source;  // the file it was loaded from, for relative paths in it
  std::string objective;
  std::vector<std::string> parameter_names;  // config keys of the search space, in order
};

// Reads a run directory's store (for show, export, resume and sweeps) without changing it;
// the constructor throws BadStoreError for a directory without an intact store.
class RunReader {
 public:
  explicit RunReader(const std::filesystem::path& directory);

  const StoredRun& run() const { return run_; }
  RunSummary summary() const;
  // Every committed generation with its evaluations, in order.
  std::vector<GenerationRecord> history() const;

 private:
  sqlite::Database database_;
  StoredRun run_;
};

}  // namespace evocpg::store

#pragma once

#include <string>
#include <vector>

#include "core/store/quarantine_records.hpp"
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

// Everything a store holds, each row parsed and checked.
struct StoreContents {
  int schema_version = 0;
  bool checksums = false;  // verified (stores of schema 1 have none)
  StoredRun run;
  RunSummary summary;
  std::vector<GenerationRecord> generations;
  std::vector<QuarantineRecord> quarantines;  // quarantine_records.hpp
};

// How much of SQLite's own checking to run first: quick_check (pages, records, free list) or
// integrity_check (quick_check, and every index against its table).
enum class FileCheck { quick, full };

// Reads and verifies a whole store in the caller's read transaction: SQLite's check of the
// file, the layout, that every value parses as what was written (JSON, numbers, statuses,
// bit strings), that generations 0..N-1 are there once each with exactly their evaluations,
// candidates 0..n-1, that the run record agrees with the last generation, and every
// checksum. Throws BadStoreError naming the table, generation and candidate of the first
// problem.
StoreContents load_store_contents(const sqlite::Database& database, FileCheck check);

}  // namespace evocpg::store

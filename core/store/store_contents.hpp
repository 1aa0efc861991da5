#pragma once

#include <functional>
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

// A store's layout and run record, verified, with what the run has committed.
struct StoreHead {
  int schema_version = 0;
  bool checksums = false;  // verified (stores of schema 1 have none)
  StoredRun run;
  RunSummary summary;        // generations and evaluations: all those committed
  double wall_time_s = 0.0;  // the committed generations' wall times, summed in order
};

// Everything a store holds, each row parsed and checked.
struct StoreContents {
  StoreHead head;
  // Every committed generation. The optimiser's state is the stored one: in a store of schema
  // 4 on, the last generation's only (the others' is null), before it every generation's.
  std::vector<GenerationRecord> generations;
  std::vector<QuarantineRecord> quarantines;  // quarantine_records.hpp
};

// The last generations of a store and what they are part of.
struct RecentContents {
  StoreHead head;
  // The last committed generations, oldest first, with their evaluations; the last one with
  // the optimiser's state after it (neither when read StoredValues::checksummed).
  std::vector<GenerationRecord> recent;
  std::vector<QuarantineRecord> quarantines;  // all of them: a table of a few rows
};

// How much of SQLite's own checking to run first: none (a bounded read), quick_check (pages,
// records, free list) or integrity_check (quick_check, and every index against its table).
enum class FileCheck { none, quick, full };

using GenerationVisitor = std::function<void(const GenerationRecord&)>;

// Reads and verifies a whole store in the caller's read transaction, one generation at a time,
// so in memory bounded whatever the history: SQLite's check of the file, the layout, that every
// value parses as what was written (JSON, numbers, statuses, bit strings), that generations
// 0..N-1 are there once each with exactly their evaluations, candidates 0..n-1, that the run
// record agrees with the last generation and counts what is there, that the optimiser's state
// is the last generation's, and every checksum. `visit` sees each generation in order (with
// what GenerationRecord::optimizer_state the store holds of it), each verified before it is
// seen. Throws BadStoreError naming the table, generation and candidate of the first problem.
StoreHead verify_store(const sqlite::Database& database, FileCheck check,
                       const GenerationVisitor& visit);
// verify_store's generations, kept.
StoreContents load_store_contents(const sqlite::Database& database, FileCheck check);

// What a bounded read does with the evaluations' values and the optimiser's state:
// - parsed: each parsed and checked as verify_store does, and kept;
// - checksummed: verified by their checksums alone and not kept, for a reader that shows
//   neither (status, show). What does not match is then read again, parsed, so the refusal
//   names the value as a parsed read would. A store without checksums (schema 1) is parsed.
enum class StoredValues { parsed, checksummed };

// Reads the last `generations` committed generations (fewer when the run has fewer) in the
// caller's read transaction and verifies what it reads as verify_store does: the layout, the
// run record, those generations with their evaluations and checksums, that they end where
// the run record says, and the optimiser's state. A store of schema 4 on is read no further,
// whatever its history; an older one, whose run record counts nothing, is verified whole as
// verify_store does (a resume brings it to the current layout).
RecentContents read_recent_contents(const sqlite::Database& database, int generations,
                                    StoredValues values = StoredValues::parsed);

}  // namespace evocpg::store

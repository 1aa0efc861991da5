#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/eval/evaluator.hpp"
#include "core/store/sqlite_database.hpp"

namespace evocpg::store {

// The workers a run quarantined (evaluator.verify), a generation's committed with it: a
// record, like an evaluation's worker, never part of a result. Table `quarantines`
// (generation, worker, candidate, detail, checksum), created by the first commit that has
// one, so a store of a run without any keeps the layout it always had, and a reader that
// does not know the table reads the rest as before. Each row carries the FNV-1a checksum of
// its other columns (store_checksums.hpp).
struct QuarantineRecord {
  int generation = 0;
  std::string worker;
  std::size_t candidate = 0;  // whose result gave the worker away
  std::string detail;         // what differed
};

// Writes the generation's quarantines in the caller's transaction (after its row).
void store_quarantines(sqlite::Database& database, int generation,
                       const std::vector<WorkerQuarantine>& quarantines);

// Every quarantine of the store in (generation, worker) order; none without the table.
// `generations` is the number of committed generations. Throws BadStoreError naming the
// table and generation of a row that does not parse, does not match its checksum, or names
// a generation, or a candidate of its generation, the store does not hold.
std::vector<QuarantineRecord> load_quarantines(const sqlite::Database& database, int generations);

}  // namespace evocpg::store

#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/store/sqlite_database.hpp"

namespace evocpg::store {

// The layout of run.sqlite (documented for sqlite3 users in README.md, "Run store"). A
// store records its layout's version in PRAGMA user_version; a reader refuses newer ones.
// Version 2 added a checksum to every generation and to the run record; version-1 stores
// are read with everything but checksums verified, and gain them when resumed. Version 3
// added where each generation's time went (generation_timing_columns); older stores are
// read without it, and a resume adds the columns, NULL for the generations before. Version 4
// keeps the optimiser's state once, the last committed generation's, in optimizer_states
// instead of in every generation's row, and the run record counts the committed generations,
// their evaluations and wall time, so that a reader needs only the last rows; a resume's
// first commit brings an older store to it.
inline constexpr int store_schema_version = 4;
inline constexpr int oldest_store_schema_version = 1;
inline constexpr int first_schema_with_timing = 3;
inline constexpr int first_schema_with_state_once = 4;
// PRAGMA application_id of every run store ("evoc"), so `file` and readers recognise it.
inline constexpr int store_application_id = 0x65766f63;

// Stored columns of a table but its checksum, in the order the checksum covers them.
struct Columns {
  std::string names;  // comma-separated, for a SELECT
  int count = 0;
};

// The run record: its identity and state, then (schema 4 on) the committed generations'
// count, evaluations and wall time summed in generation order, and the generations the
// writer's optimiser plans.
Columns run_columns(int schema_version);
// A generation's row: generation, best_fitness, best_values, mean_fitness, evaluations,
// wall_time_s, optimizer_state (before schema 4), committed_at, then (schema 3 on) the
// timing columns: records of wall time and of who computed, like an evaluation's worker
// and wall time, never a result.
Columns generation_columns(int schema_version);
inline constexpr const char* generation_timing_columns =
    "dispatch_s, queueing_s, evaluation_s, collection_s, commit_s, workers_seen, tasks_resent, "
    "backups_sent, backups_won";
inline constexpr int generation_timing_column_count = 9;
inline constexpr const char* evaluation_columns =
    "generation, candidate, parameter_values, bits, fitness, status, reason, metrics, worker, "
    "wall_time_s";
inline constexpr int evaluation_column_count = 10;
// Schema 4 on: the optimiser's state after the last committed generation.
inline constexpr const char* state_columns = "generation, state";
inline constexpr int state_column_count = 2;

std::filesystem::path store_file(const std::filesystem::path& run_directory);
// Whether `run_directory` holds a store; BadStoreError when that cannot be told (a folder on
// its path the user may not enter), which is no more an absent store than an unreadable one.
bool holds_run(const std::filesystem::path& run_directory);

// Tables of an empty store, created in the caller's transaction.
void create_store_schema(sqlite::Database& database);
// What an older store holds that the current layout keeps in the run record, counted when it
// was verified whole.
struct StoreTotals {
  std::int64_t generations = 0;
  std::int64_t evaluations = 0;
  double wall_time_s = 0.0;  // the generations' wall times summed in generation order
};
// Brings a store of an older version to the current layout in the caller's transaction: adds
// the checksum and timing columns it lacks, moves the last generation's optimiser state into
// optimizer_states and drops the others, records `totals` in the run record, and fills every
// checksum from the rows as they are (verified just before, under the writer's lock).
void upgrade_store_schema(sqlite::Database& database, int from_version, const StoreTotals& totals);
// Writes the checksum of a generation of a current store (its row and evaluations must be
// stored already).
void store_generation_checksum(sqlite::Database& database, std::int64_t generation);
void store_run_checksum(sqlite::Database& database);
void store_state_checksum(sqlite::Database& database, std::int64_t generation);

}  // namespace evocpg::store

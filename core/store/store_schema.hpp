#pragma once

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
// read without it, and a resume adds the columns, NULL for the generations before.
inline constexpr int store_schema_version = 3;
inline constexpr int oldest_store_schema_version = 1;
// PRAGMA application_id of every run store ("evoc"), so `file` and readers recognise it.
inline constexpr int store_application_id = 0x65766f63;

// Every stored column but the checksums, in the order the checksums cover them.
inline constexpr const char* run_columns =
    "id, config_hash, config_yaml, config_source, objective, parameter_names, status, "
    "termination, best_fitness, best_parameters, created_at, updated_at";
inline constexpr int run_column_count = 12;
inline constexpr const char* generation_columns =
    "generation, best_fitness, best_values, mean_fitness, evaluations, wall_time_s, "
    "optimizer_state, committed_at";
inline constexpr int generation_column_count = 8;
// Of schema 3 on, after generation_columns under the generation's checksum: records of wall
// time and of who computed, like an evaluation's worker and wall time, never a result.
inline constexpr const char* generation_timing_columns =
    "dispatch_s, queueing_s, evaluation_s, collection_s, commit_s, workers_seen, tasks_resent, "
    "backups_sent, backups_won";
inline constexpr int generation_timing_column_count = 9;
inline constexpr int first_schema_with_timing = 3;
inline constexpr const char* evaluation_columns =
    "generation, candidate, parameter_values, bits, fitness, status, reason, metrics, worker, "
    "wall_time_s";
inline constexpr int evaluation_column_count = 10;

std::filesystem::path store_file(const std::filesystem::path& run_directory);
// Whether `run_directory` holds a store; BadStoreError when that cannot be told (a folder on
// its path the user may not enter), which is no more an absent store than an unreadable one.
bool holds_run(const std::filesystem::path& run_directory);

// Tables of an empty store, created in the caller's transaction.
void create_store_schema(sqlite::Database& database);
// Brings a store of an older version to the current layout in the caller's transaction: adds
// the checksum and timing columns it lacks, and fills every checksum from the rows as they
// are (verified just before, under the writer's lock).
void upgrade_store_schema(sqlite::Database& database, int from_version);
// Writes the checksum of a generation of a current store (its row and evaluations must be
// stored already).
void store_generation_checksum(sqlite::Database& database, std::int64_t generation);
void store_run_checksum(sqlite::Database& database);

}  // namespace evocpg::store

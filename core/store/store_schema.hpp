#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/store/sqlite_database.hpp"

namespace evocpg::store {

// The layout of run.sqlite (documented for sqlite3 users in README.md, "Run store"). A
// store records its layout's version in PRAGMA user_version; a reader refuses newer ones.
// Version 2 added a checksum to every generation and to the run record; version-1 stores
// are read with everything but checksums verified, and gain them when resumed.
inline constexpr int store_schema_version = 2;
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
// Brings a version-1 store to the current layout in the caller's transaction: adds the
// checksum columns and fills them from the rows as they are.
void upgrade_store_schema(sqlite::Database& database);
// Writes the checksum of a generation (its row and evaluations must be stored already).
void store_generation_checksum(sqlite::Database& database, std::int64_t generation);
void store_run_checksum(sqlite::Database& database);

}  // namespace evocpg::store

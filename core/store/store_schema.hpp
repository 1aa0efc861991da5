#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/store/sqlite_database.hpp"

namespace evocpg::store {

// The layout of run.sqlite (documented for sqlite3 users in README.md, "Run store"). A
// store records its layout's version in PRAGMA user_version; a reader refuses newer ones.
inline constexpr int store_schema_version = 1;
// PRAGMA application_id of every run store ("evoc"), so `file` and readers recognise it.
inline constexpr int store_application_id = 0x65766f63;

std::filesystem::path store_file(const std::filesystem::path& run_directory);
bool holds_run(const std::filesystem::path& run_directory);

// Tables of an empty store, created in the caller's transaction.
void create_store_schema(sqlite::Database& database);

// Opens an existing store and checks that it is an intact evocpg store this build can read,
// without writing to it; throws BadStoreError saying what is wrong.
sqlite::Database open_existing_store(const std::filesystem::path& run_directory);

// JSON for numbers that may not be finite: NaN as null, infinities as "inf"/"-inf", so
// every double reads back bit for bit.
nlohmann::json json_number(double value);
double number_from_json(const nlohmann::json& value);

}  // namespace evocpg::store

#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace evocpg::testing {

// Every file of a directory (not recursive) but the writer's lock, with its bytes, to show
// that a command changed, added or removed nothing in it.
std::map<std::string, std::string> directory_contents(const std::filesystem::path& directory);

// Runs `statements` on a database file with the SQLite library, as a user with sqlite3 would;
// throws std::runtime_error with SQLite's message when they fail.
void run_sql(const std::filesystem::path& database, const std::string& statements);

// A store of schema 3, as evocpg wrote it before it kept the optimiser's state once: every
// generation's row holds its state (`states`, one per generation, oldest first), the run record
// no counts, and the checksums cover those layouts.
void downgrade_to_schema_3(const std::filesystem::path& file,
                           const std::vector<nlohmann::json>& states);
// A store of schema 2, as evocpg wrote it before it recorded where a generation's time went:
// no timing columns, and generation checksums over the other columns.
void downgrade_to_schema_2(const std::filesystem::path& file,
                           const std::vector<nlohmann::json>& states);
// A store of schema 1, as evocpg wrote it before checksums: the same tables without them
// (nor the timing columns of schema 3).
void downgrade_to_schema_1(const std::filesystem::path& file,
                           const std::vector<nlohmann::json>& states);

// Runs `program ARGS` to completion as the unprivileged user `nobody` (setpriv), output
// appended to `log`; its exit status, or -1 when it did not exit normally.
int run_as_nobody(const std::vector<std::string>& arguments, const std::filesystem::path& log);

// The rows of a CSV file without quoting (evocpg's numeric columns), header first.
std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& file);

}  // namespace evocpg::testing

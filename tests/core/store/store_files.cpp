#include "tests/core/store/store_files.hpp"

#include <sqlite3.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/store/sqlite_database.hpp"
#include "core/store/sqlite_statement.hpp"
#include "core/store/store_checksums.hpp"
#include "tests/core/store/command.hpp"

namespace evocpg::testing {

std::map<std::string, std::string> directory_contents(const std::filesystem::path& directory) {
  std::map<std::string, std::string> contents;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    // The writer's lock names whoever last took it (a resume that then refuses the store
    // takes it too); it is no part of the store.
    if (entry.path().filename() == "writer.lock") continue;
    contents[entry.path().filename().string()] = read_text(entry.path());
  }
  return contents;
}

void run_sql(const std::filesystem::path& database, const std::string& statements) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(database.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
    const std::string message = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    throw std::runtime_error(database.string() + ": " + message);
  }
  char* error = nullptr;
  const int code = sqlite3_exec(db, statements.c_str(), nullptr, nullptr, &error);
  const std::string message = error ? error : "";
  sqlite3_free(error);
  sqlite3_close(db);
  if (code != SQLITE_OK) throw std::runtime_error(statements + ": " + message);
}

namespace {

constexpr const char* drop_timing =
    "ALTER TABLE generations DROP COLUMN dispatch_s; "
    "ALTER TABLE generations DROP COLUMN queueing_s; "
    "ALTER TABLE generations DROP COLUMN evaluation_s; "
    "ALTER TABLE generations DROP COLUMN collection_s; "
    "ALTER TABLE generations DROP COLUMN commit_s; "
    "ALTER TABLE generations DROP COLUMN workers_seen; "
    "ALTER TABLE generations DROP COLUMN tasks_resent; "
    "ALTER TABLE generations DROP COLUMN backups_sent; "
    "ALTER TABLE generations DROP COLUMN backups_won; ";

void rewrite_checksums(const std::filesystem::path& file, int schema_version) {
  store::sqlite::Database database(file, store::sqlite::Database::Mode::read_write);
  std::vector<std::int64_t> generations;
  {
    store::sqlite::Statement select(database, "SELECT generation FROM generations");
    while (select.step()) generations.push_back(select.integer(0));
  }
  for (const std::int64_t g : generations) {
    store::sqlite::Statement update(database,
                                    "UPDATE generations SET checksum = ? WHERE generation = ?");
    update.bind(1, store::generation_checksum(database, g, schema_version)).bind(2, g);
    update.run();
  }
  store::sqlite::Statement update(database, "UPDATE run SET checksum = ?");
  update.bind(1, store::run_checksum(database, schema_version));
  update.run();
}

}  // namespace

void downgrade_to_schema_3(const std::filesystem::path& file,
                           const std::vector<nlohmann::json>& states) {
  run_sql(
      file,
      "ALTER TABLE generations ADD COLUMN optimizer_state TEXT NOT NULL DEFAULT '';"
      "DROP TABLE optimizer_states;"
      "ALTER TABLE run DROP COLUMN generations; ALTER TABLE run DROP COLUMN evaluations;"
      "ALTER TABLE run DROP COLUMN wall_time_s; ALTER TABLE run DROP COLUMN planned_generations;"
      "PRAGMA user_version = 3");
  {
    store::sqlite::Database database(file, store::sqlite::Database::Mode::read_write);
    for (std::size_t g = 0; g < states.size(); ++g) {
      store::sqlite::Statement update(
          database, "UPDATE generations SET optimizer_state = ? WHERE generation = ?");
      update.bind(1, states[g].dump()).bind(2, static_cast<std::int64_t>(g));
      update.run();
    }
  }
  rewrite_checksums(file, 3);
}

void downgrade_to_schema_2(const std::filesystem::path& file,
                           const std::vector<nlohmann::json>& states) {
  downgrade_to_schema_3(file, states);
  run_sql(file, std::string(drop_timing) + "PRAGMA user_version = 2");
  rewrite_checksums(file, 2);
}

void downgrade_to_schema_1(const std::filesystem::path& file,
                           const std::vector<nlohmann::json>& states) {
  downgrade_to_schema_3(file, states);
  run_sql(file, std::string(drop_timing) +
                    "ALTER TABLE run DROP COLUMN checksum; ALTER TABLE generations DROP COLUMN "
                    "checksum; PRAGMA user_version = 1");
}

int run_as_nobody(const std::vector<std::string>& arguments, const std::filesystem::path& log) {
  return Command(arguments, log,
                 {"/usr/bin/setpriv", "--reuid=65534", "--regid=65534", "--clear-groups",
                  "--inh-caps=-all"})
      .wait();
}

std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream cells(line);
    for (std::string field; std::getline(cells, field, ',');) fields.push_back(field);
    rows.push_back(std::move(fields));
  }
  return rows;
}

}  // namespace evocpg::testing

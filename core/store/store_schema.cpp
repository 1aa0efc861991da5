#include "core/store/store_schema.hpp"

#include <cmath>
#include <string>

#include "core/store/bad_store_error.hpp"
#include "core/store/sqlite_statement.hpp"

namespace evocpg::store {

namespace {

constexpr const char* schema_sql = R"sql(
CREATE TABLE run (
  id              INTEGER PRIMARY KEY CHECK (id = 1),
  config_hash     TEXT NOT NULL,
  config_yaml     TEXT NOT NULL,
  config_source   TEXT NOT NULL,
  objective       TEXT NOT NULL,
  parameter_names TEXT NOT NULL,
  status          TEXT NOT NULL,
  termination     TEXT NOT NULL DEFAULT '',
  best_fitness    REAL,
  best_parameters TEXT,
  created_at      TEXT NOT NULL,
  updated_at      TEXT NOT NULL
);
CREATE TABLE generations (
  generation      INTEGER PRIMARY KEY,
  best_fitness    REAL,
  best_values     TEXT NOT NULL,
  mean_fitness    REAL,
  evaluations     INTEGER NOT NULL,
  wall_time_s     REAL NOT NULL,
  optimizer_state TEXT NOT NULL,
  committed_at    TEXT NOT NULL
);
CREATE TABLE evaluations (
  generation       INTEGER NOT NULL REFERENCES generations (generation),
  candidate        INTEGER NOT NULL,
  parameter_values TEXT NOT NULL,
  bits             TEXT NOT NULL,
  fitness          REAL,
  status           TEXT NOT NULL,
  reason           TEXT NOT NULL,
  metrics          TEXT NOT NULL,
  worker           TEXT NOT NULL,
  wall_time_s      REAL NOT NULL,
  PRIMARY KEY (generation, candidate)
) WITHOUT ROWID;
)sql";

int pragma_integer(const sqlite::Database& database, const std::string& pragma) {
  sqlite::Statement statement(database, "PRAGMA " + pragma);
  return statement.step() ? static_cast<int>(statement.integer(0)) : 0;
}

}  // namespace

std::filesystem::path store_file(const std::filesystem::path& run_directory) {
  return run_directory / "run.sqlite";
}

bool holds_run(const std::filesystem::path& run_directory) {
  return std::filesystem::exists(store_file(run_directory));
}

void create_store_schema(sqlite::Database& database) {
  database.execute(schema_sql);
  database.execute("PRAGMA application_id = " + std::to_string(store_application_id));
  database.execute("PRAGMA user_version = " + std::to_string(store_schema_version));
}

sqlite::Database open_existing_store(const std::filesystem::path& run_directory) {
  const std::filesystem::path file = store_file(run_directory);
  if (!std::filesystem::is_regular_file(file)) {
    throw BadStoreError(run_directory.string() + ": no run here (" + file.filename().string() +
                        " not found)");
  }
  try {
    sqlite::Database database(file, sqlite::Database::Mode::read_write);
    // Whole-file check first: a truncated or overwritten store must be refused before
    // anything reads (or, resuming, writes) a half-valid history.
    sqlite::Statement check(database, "PRAGMA quick_check");
    std::string problems;
    while (check.step()) {
      const std::string line = check.text(0);
      if (line != "ok") problems += (problems.empty() ? "" : "; ") + line;
    }
    if (!problems.empty()) {
      throw BadStoreError(file.string() + ": damaged run store: " + problems);
    }
    if (pragma_integer(database, "application_id") != store_application_id) {
      throw BadStoreError(file.string() + ": not an evocpg run store");
    }
    const int version = pragma_integer(database, "user_version");
    if (version > store_schema_version) {
      throw BadStoreError(file.string() + ": written by a newer evocpg (store schema " +
                          std::to_string(version) + "; this build reads up to " +
                          std::to_string(store_schema_version) + ")");
    }
    sqlite::Statement run(database, "SELECT count(*) FROM run");
    if (!run.step() || run.integer(0) != 1) {
      throw BadStoreError(file.string() + ": the store holds no run record");
    }
    return database;
  } catch (const sqlite::Error& e) {
    if (e.is_damage()) throw BadStoreError(std::string("damaged run store: ") + e.what());
    throw;
  }
}

nlohmann::json json_number(double value) {
  if (std::isnan(value)) return nullptr;
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return value;
}

double number_from_json(const nlohmann::json& value) {
  if (value.is_null()) return NAN;
  if (value.is_string()) return value.get<std::string>() == "-inf" ? -HUGE_VAL : HUGE_VAL;
  return value.get<double>();
}

}  // namespace evocpg::store

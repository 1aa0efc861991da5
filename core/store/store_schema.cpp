#include "core/store/store_schema.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "core/store/bad_store_error.hpp"
#include "core/store/sqlite_statement.hpp"
#include "core/store/store_checksums.hpp"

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
  updated_at      TEXT NOT NULL,
  generations     INTEGER NOT NULL DEFAULT 0,
  evaluations     INTEGER NOT NULL DEFAULT 0,
  wall_time_s     REAL NOT NULL DEFAULT 0,
  planned_generations INTEGER NOT NULL DEFAULT 0,
  checksum        TEXT NOT NULL DEFAULT ''
);
CREATE TABLE generations (
  generation      INTEGER PRIMARY KEY,
  best_fitness    REAL,
  best_values     TEXT NOT NULL,
  mean_fitness    REAL,
  evaluations     INTEGER NOT NULL,
  wall_time_s     REAL NOT NULL,
  committed_at    TEXT NOT NULL,
  dispatch_s      REAL,
  queueing_s      REAL,
  evaluation_s    REAL,
  collection_s    REAL,
  commit_s        REAL,
  workers_seen    INTEGER,
  tasks_resent    INTEGER,
  backups_sent    INTEGER,
  backups_won     INTEGER,
  checksum        TEXT NOT NULL DEFAULT ''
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

constexpr const char* state_table_sql = R"sql(
CREATE TABLE optimizer_states (
  generation INTEGER PRIMARY KEY REFERENCES generations (generation),
  state      TEXT NOT NULL,
  checksum   TEXT NOT NULL DEFAULT ''
);
)sql";

void bring_to_one_state(sqlite::Database& database, const StoreTotals& totals) {
  database.execute(state_table_sql);
  database.execute(
      "INSERT INTO optimizer_states (generation, state) SELECT generation, optimizer_state "
      "FROM generations ORDER BY generation DESC LIMIT 1");
  // Rewrites the table without the states: once, in the first commit under this layout.
  database.execute("ALTER TABLE generations DROP COLUMN optimizer_state");
  database.execute(
      "ALTER TABLE run ADD COLUMN generations INTEGER NOT NULL DEFAULT 0;"
      "ALTER TABLE run ADD COLUMN evaluations INTEGER NOT NULL DEFAULT 0;"
      "ALTER TABLE run ADD COLUMN wall_time_s REAL NOT NULL DEFAULT 0;"
      "ALTER TABLE run ADD COLUMN planned_generations INTEGER NOT NULL DEFAULT 0");
  sqlite::Statement update(database,
                           "UPDATE run SET generations = ?, evaluations = ?, wall_time_s = ?");
  update.bind(1, totals.generations).bind(2, totals.evaluations).bind(3, totals.wall_time_s);
  update.run();
  if (totals.generations > 0) store_state_checksum(database, totals.generations - 1);
}

}  // namespace

std::filesystem::path store_file(const std::filesystem::path& run_directory) {
  return run_directory / "run.sqlite";
}

bool holds_run(const std::filesystem::path& run_directory) {
  const std::filesystem::path file = store_file(run_directory);
  std::error_code error;
  const bool exists = std::filesystem::exists(file, error);
  if (error) throw BadStoreError(file.string() + ": cannot read: " + error.message());
  return exists;
}

Columns run_columns(int schema_version) {
  Columns columns{
      "id, config_hash, config_yaml, config_source, objective, parameter_names, status, "
      "termination, best_fitness, best_parameters, created_at, updated_at",
      12};
  if (schema_version >= first_schema_with_state_once) {
    columns.names += ", generations, evaluations, wall_time_s, planned_generations";
    columns.count += 4;
  }
  return columns;
}

Columns generation_columns(int schema_version) {
  Columns columns{"generation, best_fitness, best_values, mean_fitness, evaluations, wall_time_s",
                  6};
  if (schema_version < first_schema_with_state_once) {
    columns.names += ", optimizer_state";
    ++columns.count;
  }
  columns.names += ", committed_at";
  ++columns.count;
  if (schema_version >= first_schema_with_timing) {
    columns.names += std::string(", ") + generation_timing_columns;
    columns.count += generation_timing_column_count;
  }
  return columns;
}

void create_store_schema(sqlite::Database& database) {
  database.execute(schema_sql);
  database.execute(state_table_sql);
  database.execute("PRAGMA application_id = " + std::to_string(store_application_id));
  database.execute("PRAGMA user_version = " + std::to_string(store_schema_version));
}

void upgrade_store_schema(sqlite::Database& database, int from_version, const StoreTotals& totals) {
  if (from_version < 2) {
    database.execute(
        "ALTER TABLE run ADD COLUMN checksum TEXT NOT NULL DEFAULT '';"
        "ALTER TABLE generations ADD COLUMN checksum TEXT NOT NULL DEFAULT ''");
  }
  if (from_version < first_schema_with_timing) {
    // NULL: not recorded. Wall times of generations computed before are gone.
    database.execute(
        "ALTER TABLE generations ADD COLUMN dispatch_s REAL;"
        "ALTER TABLE generations ADD COLUMN queueing_s REAL;"
        "ALTER TABLE generations ADD COLUMN evaluation_s REAL;"
        "ALTER TABLE generations ADD COLUMN collection_s REAL;"
        "ALTER TABLE generations ADD COLUMN commit_s REAL;"
        "ALTER TABLE generations ADD COLUMN workers_seen INTEGER;"
        "ALTER TABLE generations ADD COLUMN tasks_resent INTEGER;"
        "ALTER TABLE generations ADD COLUMN backups_sent INTEGER;"
        "ALTER TABLE generations ADD COLUMN backups_won INTEGER");
  }
  if (from_version < first_schema_with_state_once) bring_to_one_state(database, totals);
  std::vector<std::int64_t> generations;
  {
    sqlite::Statement select(database, "SELECT generation FROM generations");
    while (select.step()) generations.push_back(select.integer(0));
  }
  for (const std::int64_t generation : generations) store_generation_checksum(database, generation);
  store_run_checksum(database);
  database.execute("PRAGMA user_version = " + std::to_string(store_schema_version));
}

void store_generation_checksum(sqlite::Database& database, std::int64_t generation) {
  sqlite::Statement update(database, "UPDATE generations SET checksum = ? WHERE generation = ?");
  update.bind(1, generation_checksum(database, generation, store_schema_version))
      .bind(2, generation);
  update.run();
}

void store_run_checksum(sqlite::Database& database) {
  sqlite::Statement update(database, "UPDATE run SET checksum = ?");
  update.bind(1, run_checksum(database, store_schema_version));
  update.run();
}

void store_state_checksum(sqlite::Database& database, std::int64_t generation) {
  sqlite::Statement update(database,
                           "UPDATE optimizer_states SET checksum = ? WHERE generation = ?");
  update.bind(1, state_checksum(database, generation)).bind(2, generation);
  update.run();
}

}  // namespace evocpg::store

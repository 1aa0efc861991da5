#include "core/store/quarantine_records.hpp"

#include "core/store/bad_store_error.hpp"
#include "core/store/sqlite_statement.hpp"
#include "core/store/store_checksums.hpp"

namespace evocpg::store {

namespace {

constexpr const char* quarantine_columns = "generation, worker, candidate, detail";
constexpr int quarantine_column_count = 4;

bool has_table(const sqlite::Database& database) {
  sqlite::Statement table(database,
                          "SELECT 1 FROM sqlite_master WHERE type = 'table' AND "
                          "name = 'quarantines'");
  return table.step();
}

}  // namespace

void store_quarantines(sqlite::Database& database, int generation,
                       const std::vector<WorkerQuarantine>& quarantines) {
  if (quarantines.empty()) return;
  database.execute(R"sql(
CREATE TABLE IF NOT EXISTS quarantines (
  generation INTEGER NOT NULL REFERENCES generations (generation),
  worker     TEXT NOT NULL,
  candidate  INTEGER NOT NULL,
  detail     TEXT NOT NULL,
  checksum   TEXT NOT NULL,
  PRIMARY KEY (generation, worker)
) WITHOUT ROWID)sql");
  sqlite::Statement insert(
      database,
      "INSERT INTO quarantines (generation, worker, candidate, detail, checksum) "
      "VALUES (?, ?, ?, ?, '')");
  sqlite::Statement row(database, std::string("SELECT ") + quarantine_columns +
                                      " FROM quarantines WHERE generation = ? AND worker = ?");
  sqlite::Statement update(
      database, "UPDATE quarantines SET checksum = ? WHERE generation = ? AND worker = ?");
  for (const WorkerQuarantine& quarantine : quarantines) {
    insert.bind(1, std::int64_t{generation})
        .bind(2, quarantine.worker)
        .bind(3, static_cast<std::int64_t>(quarantine.task))
        .bind(4, quarantine.detail);
    insert.run();
    // The checksum of the values as SQLite returns them, as every checksum of the store.
    RowChecksum checksum;
    row.bind(1, std::int64_t{generation}).bind(2, quarantine.worker);
    while (row.step()) checksum.add_row(row, quarantine_column_count);
    row.reset();
    update.bind(1, checksum.hex()).bind(2, std::int64_t{generation}).bind(3, quarantine.worker);
    update.run();
  }
}

std::vector<QuarantineRecord> load_quarantines(const sqlite::Database& database, int generations) {
  std::vector<QuarantineRecord> records;
  if (!has_table(database)) return records;
  const std::string file = database.file().string();
  sqlite::Statement rows(database, std::string("SELECT ") + quarantine_columns +
                                       ", checksum FROM quarantines ORDER BY generation, worker");
  // The count each generation's row records, so that a reader of a few recent generations
  // checks a quarantine of an old one without reading that generation's evaluations.
  sqlite::Statement count(database, "SELECT evaluations FROM generations WHERE generation = ?");
  using Type = sqlite::Statement::Type;
  while (rows.step()) {
    const bool typed = rows.type(0) == Type::integer && rows.type(1) == Type::text &&
                       rows.type(2) == Type::integer && rows.type(3) == Type::text &&
                       rows.type(4) == Type::text;
    const std::string place =
        file + ": damaged run store: table quarantines, generation " +
        (rows.type(0) == Type::integer ? std::to_string(rows.integer(0)) : rows.text(0));
    if (!typed) throw BadStoreError(place + ": a value of the wrong type");
    RowChecksum checksum;
    checksum.add_row(rows, quarantine_column_count);
    if (checksum.hex() != rows.text(4)) {
      throw BadStoreError(place + ": the checksum does not match the row");
    }
    const std::int64_t generation = rows.integer(0);
    const std::int64_t candidate = rows.integer(2);
    if (generation < 0 || generation >= generations) {
      throw BadStoreError(place + ": no such generation is committed");
    }
    count.bind(1, generation);
    const std::int64_t evaluations = count.step() ? count.integer(0) : 0;
    count.reset();
    if (candidate < 0 || candidate >= evaluations) {
      throw BadStoreError(place + ": the generation has no candidate " + std::to_string(candidate));
    }
    records.push_back({static_cast<int>(generation), rows.text(1),
                       static_cast<std::size_t>(candidate), rows.text(3)});
  }
  return records;
}

}  // namespace evocpg::store

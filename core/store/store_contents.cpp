#include "core/store/store_contents.hpp"

#include <sqlite3.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>
#include <string_view>

#include "core/config/value.hpp"
#include "core/json/json_number.hpp"
#include "core/store/bad_store_error.hpp"
#include "core/store/sqlite_statement.hpp"
#include "core/store/store_checksums.hpp"
#include "core/store/store_schema.hpp"

namespace evocpg::store {

namespace {

using Type = sqlite::Statement::Type;

// Where in the store a value was read, for the message that refuses it.
class Where {
 public:
  Where(std::string file, std::string place) : file_(std::move(file)), place_(std::move(place)) {}

  [[noreturn]] void damaged(const std::string& problem) const {
    throw BadStoreError(file_ + ": damaged run store: " + place_ + ": " + problem);
  }
  [[noreturn]] void damaged(const char* column, const std::string& problem) const {
    damaged(std::string("column ") + column + ": " + problem);
  }

 private:
  std::string file_;
  std::string place_;
};

const char* type_name(Type type) {
  switch (type) {
    case Type::integer:
      return "an integer";
    case Type::real:
      return "a real";
    case Type::text:
      return "a text";
    case Type::blob:
      return "a blob";
    case Type::null:
      return "NULL";
  }
  return "?";
}

std::int64_t integer_at(const sqlite::Statement& row, int column, const char* name,
                        const Where& where) {
  if (row.type(column) != Type::integer) {
    where.damaged(name, std::string(type_name(row.type(column))) + ", not an integer");
  }
  return row.integer(column);
}

// A REAL column: NULL stands for NaN.
double real_at(const sqlite::Statement& row, int column, const char* name, const Where& where) {
  const Type type = row.type(column);
  if (type != Type::real && type != Type::null) {
    where.damaged(name, std::string(type_name(type)) + ", not a number");
  }
  return row.real(column);
}

std::string text_at(const sqlite::Statement& row, int column, const char* name,
                    const Where& where) {
  if (row.type(column) != Type::text) {
    where.damaged(name, std::string(type_name(row.type(column))) + ", not a text");
  }
  std::string text = row.text(column);
  try {
    (void)nlohmann::json(text).dump();  // throws for what is not UTF-8
  } catch (const nlohmann::json::exception&) {
    where.damaged(name, "not UTF-8 text");
  }
  return text;
}

// nlohmann's message ends with the text it read last, which may be most of a long column:
// cut as a config error cuts a value, so that a damaged row is not a page-long line.
std::string json_problem(const nlohmann::json::exception& e) {
  const std::string what = e.what();
  constexpr std::string_view last_read = "; last read: ";
  const std::size_t at = what.find(last_read);
  if (at == std::string::npos) return what;
  const std::size_t excerpt = at + last_read.size();
  return what.substr(0, excerpt) + config::shown_text(std::string_view(what).substr(excerpt));
}

nlohmann::json json_at(const sqlite::Statement& row, int column, const char* name,
                       const Where& where) {
  const std::string text = text_at(row, column, name, where);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    where.damaged(name, "not JSON: " + json_problem(e));
  }
}

double number_in(const nlohmann::json& value, const char* name, const Where& where) {
  try {
    return number_from_json(value);
  } catch (const std::exception& e) {
    where.damaged(name, e.what());
  }
}

std::vector<double> numbers_at(const sqlite::Statement& row, int column, const char* name,
                               const Where& where) {
  const nlohmann::json list = json_at(row, column, name, where);
  if (!list.is_array()) where.damaged(name, "not a JSON list");
  std::vector<double> values;
  for (const auto& v : list) values.push_back(number_in(v, name, where));
  return values;
}

bool same_number(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) ||
         std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

std::string file_of(const sqlite::Database& database) {
  return database.file().string();
}

void check_file(const sqlite::Database& database, FileCheck check) {
  sqlite::Statement statement(
      database, check == FileCheck::full ? "PRAGMA integrity_check" : "PRAGMA quick_check");
  std::string problems;
  int count = 0;
  while (statement.step()) {
    const std::string line = statement.text(0);
    if (line == "ok") continue;
    if (++count <= 5) problems += (problems.empty() ? "" : "; ") + line;
  }
  if (count > 5) problems += "; and " + std::to_string(count - 5) + " more";
  if (!problems.empty()) Where(file_of(database), "the file").damaged(problems);
}

int pragma_integer(const sqlite::Database& database, const std::string& pragma) {
  sqlite::Statement statement(database, "PRAGMA " + pragma);
  return statement.step() ? static_cast<int>(statement.integer(0)) : 0;
}

std::vector<std::string> split_columns(const std::string& list) {
  std::vector<std::string> names;
  std::size_t start = 0;
  while (start < list.size()) {
    const std::size_t comma = list.find(',', start);
    const std::size_t end = comma == std::string::npos ? list.size() : comma;
    std::string name = list.substr(start, end - start);
    name.erase(0, name.find_first_not_of(' '));
    names.push_back(name);
    start = end + 1;
  }
  return names;
}

void check_table(const sqlite::Database& database, const char* table, std::string columns,
                 bool with_checksum) {
  const Where where(file_of(database), std::string("table ") + table);
  std::set<std::string> present;
  sqlite::Statement info(database, "SELECT name FROM pragma_table_info(?)");
  info.bind(1, std::string_view(table));
  while (info.step()) present.insert(info.text(0));
  if (present.empty()) where.damaged("the table is missing");
  std::vector<std::string> expected = split_columns(columns);
  if (with_checksum) expected.push_back("checksum");
  for (const auto& column : expected) {
    if (!present.count(column)) where.damaged("the column " + column + " is missing");
  }
}

StoredRun read_run(const sqlite::Database& database, const StoreContents& contents,
                   RunSummary& summary) {
  const Where where(file_of(database), "table run");
  sqlite::Statement count(database, "SELECT count(*) FROM run");
  count.step();
  if (count.integer(0) != 1) {
    where.damaged(std::to_string(count.integer(0)) + " run records, not 1");
  }
  sqlite::Statement row(database, std::string("SELECT ") + run_columns +
                                      (contents.checksums ? ", checksum" : "") + " FROM run");
  row.step();
  if (integer_at(row, 0, "id", where) != 1) where.damaged("id", "not 1");
  StoredRun run;
  run.config_hash = text_at(row, 1, "config_hash", where);
  run.config_yaml = text_at(row, 2, "config_yaml", where);
  run.config_source = text_at(row, 3, "config_source", where);
  run.objective = text_at(row, 4, "objective", where);
  const nlohmann::json names = json_at(row, 5, "parameter_names", where);
  if (!names.is_array()) where.damaged("parameter_names", "not a JSON list");
  for (const auto& name : names) {
    if (!name.is_string()) where.damaged("parameter_names", name.dump() + " is not a name");
    run.parameter_names.push_back(name.get<std::string>());
  }
  summary.status = text_at(row, 6, "status", where);
  if (summary.status != "running" && summary.status != "interrupted" &&
      summary.status != "finished") {
    where.damaged("status", "'" + summary.status + "' is not running, interrupted or finished");
  }
  summary.termination = text_at(row, 7, "termination", where);
  summary.best_fitness = real_at(row, 8, "best_fitness", where);
  if (row.type(9) != Type::null) {
    summary.has_best = true;
    const nlohmann::json parameters = json_at(row, 9, "best_parameters", where);
    if (!parameters.is_object()) where.damaged("best_parameters", "not a JSON map");
    for (const auto& [name, value] : parameters.items()) {
      summary.best_parameters.emplace_back(name, number_in(value, "best_parameters", where));
    }
  }
  text_at(row, 10, "created_at", where);
  text_at(row, 11, "updated_at", where);
  if (contents.checksums) {
    const std::string stored = text_at(row, run_column_count, "checksum", where);
    if (stored != run_checksum(database)) {
      where.damaged("checksum mismatch: a value of the run record changed after it was written");
    }
  }
  return run;
}

bool has_timing(const StoreContents& contents) {
  return contents.schema_version >= first_schema_with_timing;
}

std::string generation_columns_of(const StoreContents& contents) {
  std::string columns = generation_columns;
  if (has_timing(contents)) columns += std::string(", ") + generation_timing_columns;
  return columns;
}

// The timing columns from `first` on: all NULL (a generation committed before they were
// recorded) or all set, durations as non-negative numbers and counts as non-negative integers.
std::optional<GenerationTiming> timing_at(const sqlite::Statement& row, int first,
                                          const Where& where) {
  const std::vector<std::string> names = split_columns(generation_timing_columns);
  int nulls = 0;
  for (int i = 0; i < generation_timing_column_count; ++i) {
    if (row.type(first + i) == Type::null) ++nulls;
  }
  if (nulls == generation_timing_column_count) return std::nullopt;
  const auto seconds = [&](int i) {
    const char* name = names[static_cast<std::size_t>(i)].c_str();
    if (row.type(first + i) != Type::real) {
      where.damaged(name, std::string(type_name(row.type(first + i))) + ", not a number");
    }
    const double value = row.real(first + i);
    if (!(value >= 0.0) || !std::isfinite(value)) where.damaged(name, "not a duration");
    return value;
  };
  const auto count = [&](int i) {
    const char* name = names[static_cast<std::size_t>(i)].c_str();
    const std::int64_t value = integer_at(row, first + i, name, where);
    if (value < 0 || value > std::numeric_limits<int>::max()) where.damaged(name, "not a count");
    return static_cast<int>(value);
  };
  GenerationTiming timing;
  timing.batch.dispatch_s = seconds(0);
  timing.batch.queueing_s = seconds(1);
  timing.batch.evaluation_s = seconds(2);
  timing.batch.collection_s = seconds(3);
  timing.commit_s = seconds(4);
  timing.batch.workers_seen = count(5);
  timing.batch.tasks_resent = count(6);
  timing.batch.backups_sent = count(7);
  timing.batch.backups_won = count(8);
  return timing;
}

void read_generations(const sqlite::Database& database, StoreContents& contents,
                      std::vector<std::int64_t>& expected_evaluations,
                      std::vector<std::string>& checksums) {
  const std::string file = file_of(database);
  sqlite::Statement row(database, "SELECT " + generation_columns_of(contents) +
                                      (contents.checksums ? ", checksum" : "") +
                                      " FROM generations ORDER BY generation");
  const int checksum_column =
      generation_column_count + (has_timing(contents) ? generation_timing_column_count : 0);
  while (row.step()) {
    const std::int64_t expected = static_cast<std::int64_t>(contents.generations.size());
    const Where table(file, "table generations");
    const std::int64_t number = integer_at(row, 0, "generation", table);
    if (number < expected) {
      table.damaged("generation " + std::to_string(number) + " appears more than once");
    }
    if (number > expected) {
      table.damaged("generation " + std::to_string(expected) + " is missing (the next is " +
                    std::to_string(number) + ")");
    }
    const Where where(file, "table generations, generation " + std::to_string(number));
    GenerationRecord record;
    record.generation = static_cast<int>(number);
    record.best_fitness = real_at(row, 1, "best_fitness", where);
    record.best_values = numbers_at(row, 2, "best_values", where);
    record.mean_fitness = real_at(row, 3, "mean_fitness", where);
    const std::int64_t evaluations = integer_at(row, 4, "evaluations", where);
    if (evaluations < 0) where.damaged("evaluations", "negative");
    const Type wall_time = row.type(5);
    if (wall_time != Type::real) where.damaged("wall_time_s", "not a number");
    record.wall_time_s = row.real(5);
    record.optimizer_state = json_at(row, 6, "optimizer_state", where);
    if (!record.optimizer_state.is_object()) where.damaged("optimizer_state", "not a JSON map");
    text_at(row, 7, "committed_at", where);
    if (has_timing(contents)) record.timing = timing_at(row, generation_column_count, where);
    if (contents.checksums) {
      checksums.push_back(text_at(row, checksum_column, "checksum", where));
    }
    expected_evaluations.push_back(evaluations);
    contents.generations.push_back(std::move(record));
  }
}

void read_evaluations(const sqlite::Database& database, StoreContents& contents,
                      const std::vector<std::int64_t>& expected_evaluations) {
  const std::string file = file_of(database);
  sqlite::Statement row(database, std::string("SELECT ") + evaluation_columns +
                                      " FROM evaluations ORDER BY generation, candidate");
  std::optional<std::size_t> value_count;
  std::optional<std::size_t> bit_count;
  while (row.step()) {
    const Where table(file, "table evaluations");
    const std::int64_t generation = integer_at(row, 0, "generation", table);
    if (generation < 0 || generation >= static_cast<std::int64_t>(contents.generations.size())) {
      Where(file, "table generations, generation " + std::to_string(generation))
          .damaged("the row is missing, yet table evaluations holds evaluations of it");
    }
    GenerationRecord& owner = contents.generations[static_cast<std::size_t>(generation)];
    const Where in_generation(file, "table evaluations, generation " + std::to_string(generation));
    const std::int64_t candidate = integer_at(row, 1, "candidate", in_generation);
    const auto expected = static_cast<std::int64_t>(owner.evaluations.size());
    if (candidate != expected) {
      in_generation.damaged("candidate " + std::to_string(expected) + " is missing (the next is " +
                            std::to_string(candidate) + ")");
    }
    if (candidate >= expected_evaluations[static_cast<std::size_t>(generation)]) {
      in_generation.damaged(
          "candidate " + std::to_string(candidate) + " is more than the generation's " +
          std::to_string(expected_evaluations[static_cast<std::size_t>(generation)]) +
          " evaluations");
    }
    const Where where(file, "table evaluations, generation " + std::to_string(generation) +
                                ", candidate " + std::to_string(candidate));
    EvaluationRecord record;
    record.generation = static_cast<int>(generation);
    record.index = static_cast<std::size_t>(candidate);
    record.values = numbers_at(row, 2, "parameter_values", where);
    if (value_count && *value_count != record.values.size()) {
      where.damaged("parameter_values", std::to_string(record.values.size()) + " values, not " +
                                            std::to_string(*value_count));
    }
    value_count = record.values.size();
    record.bits = text_at(row, 3, "bits", where);
    if (record.bits.find_first_not_of("01") != std::string::npos) {
      where.damaged("bits", "'" + record.bits + "' is not a bit string");
    }
    if (bit_count && *bit_count != record.bits.size()) {
      where.damaged(
          "bits", std::to_string(record.bits.size()) + " bits, not " + std::to_string(*bit_count));
    }
    bit_count = record.bits.size();
    Evaluation& evaluation = record.result.evaluation;
    evaluation.fitness = real_at(row, 4, "fitness", where);
    const std::string status = text_at(row, 5, "status", where);
    try {
      evaluation.status = eval_status_from_string(status);
    } catch (const std::invalid_argument& e) {
      where.damaged("status", e.what());
    }
    evaluation.reason = text_at(row, 6, "reason", where);
    const nlohmann::json metrics = json_at(row, 7, "metrics", where);
    if (!metrics.is_object()) where.damaged("metrics", "not a JSON map");
    for (const auto& [name, value] : metrics.items()) {
      evaluation.metrics[name] = number_in(value, "metrics", where);
    }
    record.result.worker = text_at(row, 8, "worker", where);
    if (row.type(9) != Type::real) where.damaged("wall_time_s", "not a number");
    record.result.wall_time_s = row.real(9);
    owner.evaluations.push_back(std::move(record));
  }
  for (const auto& g : contents.generations) {
    const auto expected = expected_evaluations[static_cast<std::size_t>(g.generation)];
    if (static_cast<std::int64_t>(g.evaluations.size()) != expected) {
      Where(file, "table evaluations, generation " + std::to_string(g.generation))
          .damaged("candidate " + std::to_string(g.evaluations.size()) +
                   " is missing: the generation has " + std::to_string(g.evaluations.size()) +
                   " of its " + std::to_string(expected) + " evaluations");
    }
  }
}

void check_checksums(const sqlite::Database& database, const std::vector<std::string>& checksums,
                     int schema_version) {
  for (std::size_t g = 0; g < checksums.size(); ++g) {
    if (checksums[g] !=
        generation_checksum(database, static_cast<std::int64_t>(g), schema_version)) {
      Where(file_of(database), "table generations, generation " + std::to_string(g))
          .damaged(
              "checksum mismatch: a value of the generation or of one of its evaluations "
              "changed after it was committed");
    }
  }
}

// The run record is rewritten with every commit, from the same best solution as the
// generation's row.
void check_run_against_history(const sqlite::Database& database, const StoreContents& contents) {
  const Where where(file_of(database), "table run");
  const RunSummary& summary = contents.summary;
  if (contents.generations.empty()) {
    if (summary.has_best) where.damaged("best_parameters", "set, but no generation is committed");
    return;
  }
  const GenerationRecord& last = contents.generations.back();
  const std::string of_last = "generation " + std::to_string(last.generation) + "'s best";
  if (!summary.has_best) where.damaged("best_parameters", "missing, unlike " + of_last);
  if (!same_number(summary.best_fitness, last.best_fitness)) {
    where.damaged("best_fitness", "differs from " + of_last);
  }
  if (summary.best_parameters.size() != last.best_values.size()) {
    where.damaged("best_parameters", "another number of values than " + of_last);
  }
  const auto& names = contents.run.parameter_names;
  if (names.size() != last.best_values.size()) return;  // spaces without config keys
  for (std::size_t i = 0; i < names.size(); ++i) {
    bool found = false;
    for (const auto& [name, value] : summary.best_parameters) {
      if (name == names[i]) found = same_number(value, last.best_values[i]);
    }
    if (!found) where.damaged("best_parameters", names[i] + " differs from " + of_last);
  }
}

}  // namespace

StoreContents load_store_contents(const sqlite::Database& database, FileCheck check) {
  const std::string file = file_of(database);
  StoreContents contents;
  try {
    check_file(database, check);
    if (pragma_integer(database, "application_id") != store_application_id) {
      throw BadStoreError(file + ": not an evocpg run store (PRAGMA application_id)");
    }
    contents.schema_version = pragma_integer(database, "user_version");
    if (contents.schema_version > store_schema_version) {
      throw BadStoreError(file + ": written by a newer evocpg (store schema " +
                          std::to_string(contents.schema_version) + "; this build reads up to " +
                          std::to_string(store_schema_version) + ")");
    }
    if (contents.schema_version < oldest_store_schema_version) {
      throw BadStoreError(file + ": damaged run store: unknown store schema " +
                          std::to_string(contents.schema_version));
    }
    contents.checksums = contents.schema_version >= 2;
    check_table(database, "run", run_columns, contents.checksums);
    check_table(database, "generations", generation_columns_of(contents), contents.checksums);
    check_table(database, "evaluations", evaluation_columns, false);
    contents.run = read_run(database, contents, contents.summary);
    std::vector<std::int64_t> expected_evaluations;
    std::vector<std::string> checksums;
    read_generations(database, contents, expected_evaluations, checksums);
    read_evaluations(database, contents, expected_evaluations);
    check_checksums(database, checksums, contents.schema_version);
    check_run_against_history(database, contents);
    std::vector<std::size_t> candidates;
    for (const GenerationRecord& g : contents.generations)
      candidates.push_back(g.evaluations.size());
    contents.quarantines = load_quarantines(database, candidates);
  } catch (const sqlite::Error& e) {
    // The statements are this build's own, so a failure to prepare or run them on an intact
    // file means the file no longer holds the layout it declares.
    const int primary = e.code() & 0xff;
    if (e.is_damage() || primary == SQLITE_ERROR || primary == SQLITE_TOOBIG ||
        primary == SQLITE_MISMATCH || primary == SQLITE_RANGE) {
      throw BadStoreError(std::string("damaged run store: ") + e.what());
    }
    throw;
  }
  contents.summary.generations = static_cast<int>(contents.generations.size());
  for (const auto& g : contents.generations) contents.summary.evaluations += g.evaluations.size();
  return contents;
}

}  // namespace evocpg::store

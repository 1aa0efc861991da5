#include "core/store/store_contents.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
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

std::string unchecked_text_at(const sqlite::Statement& row, int column, const char* name,
                              const Where& where) {
  if (row.type(column) != Type::text) {
    where.damaged(name, std::string(type_name(row.type(column))) + ", not a text");
  }
  return row.text(column);
}

std::string text_at(const sqlite::Statement& row, int column, const char* name,
                    const Where& where) {
  std::string text = unchecked_text_at(row, column, name, where);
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
  // The parser refuses what is not UTF-8 itself.
  const std::string text = unchecked_text_at(row, column, name, where);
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
  if (check == FileCheck::none) return;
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

// The columns of every table, by table: one query, whatever the tables.
using Layout = std::map<std::string, std::set<std::string>>;

Layout layout_of(const sqlite::Database& database) {
  sqlite::Statement info(database,
                         "SELECT t.name, c.name FROM sqlite_schema AS t, pragma_table_info(t.name) "
                         "AS c WHERE t.type = 'table'");
  Layout layout;
  while (info.step()) layout[info.text(0)].insert(info.text(1));
  return layout;
}

void check_table(const sqlite::Database& database, const Layout& layout, const char* table,
                 const std::string& columns, bool with_checksum) {
  const Where where(file_of(database), std::string("table ") + table);
  const auto found = layout.find(table);
  if (found == layout.end()) where.damaged("the table is missing");
  const std::set<std::string>& present = found->second;
  std::vector<std::string> expected = split_columns(columns);
  if (with_checksum) expected.push_back("checksum");
  for (const auto& column : expected) {
    if (!present.count(column)) where.damaged("the column " + column + " is missing");
  }
}

StoredRun read_run(const sqlite::Database& database, StoreHead& head) {
  const Where where(file_of(database), "table run");
  sqlite::Statement count(database, "SELECT count(*) FROM run");
  count.step();
  if (count.integer(0) != 1) {
    where.damaged(std::to_string(count.integer(0)) + " run records, not 1");
  }
  const Columns columns = run_columns(head.schema_version);
  sqlite::Statement row(
      database, "SELECT " + columns.names + (head.checksums ? ", checksum" : "") + " FROM run");
  row.step();
  RowChecksum checksum;
  checksum.add_row(row, columns.count);  // before any value is read, which may convert it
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
  RunSummary& summary = head.summary;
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
  if (head.schema_version >= first_schema_with_state_once) {
    const std::int64_t generations = integer_at(row, 12, "generations", where);
    const std::int64_t evaluations = integer_at(row, 13, "evaluations", where);
    if (generations < 0 || generations > std::numeric_limits<int>::max()) {
      where.damaged("generations", "not a count");
    }
    if (evaluations < 0) where.damaged("evaluations", "not a count");
    summary.generations = static_cast<int>(generations);
    summary.evaluations = static_cast<std::size_t>(evaluations);
    if (row.type(14) != Type::real) where.damaged("wall_time_s", "not a number");
    head.wall_time_s = row.real(14);
    const std::int64_t planned = integer_at(row, 15, "planned_generations", where);
    if (planned < 0 || planned > std::numeric_limits<int>::max()) {
      where.damaged("planned_generations", "not a count");
    }
    summary.planned_generations = static_cast<int>(planned);
  }
  if (head.checksums) {
    const std::string stored = text_at(row, columns.count, "checksum", where);
    if (stored != checksum.hex()) {
      where.damaged("checksum mismatch: a value of the run record changed after it was written");
    }
  }
  return run;
}

bool has_timing(const StoreHead& head) {
  return head.schema_version >= first_schema_with_timing;
}

bool state_once(const StoreHead& head) {
  return head.schema_version >= first_schema_with_state_once;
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

nlohmann::json state_at(const sqlite::Statement& row, int column, const char* name,
                        const Where& where) {
  nlohmann::json state = json_at(row, column, name, where);
  if (!state.is_object()) where.damaged(name, "not a JSON map");
  return state;
}

// Thrown where values read by their checksum alone do not match it: the caller reads them
// again, parsed, for the message that names the value.
struct ChecksumMismatch {};

// Schema 4 on: the one optimiser state, the last committed generation's (none before the
// first), verified against its checksum.
struct LastState {
  std::int64_t generation = -1;
  nlohmann::json state;
};

LastState read_last_state(const sqlite::Database& database, const StoreHead& head,
                          StoredValues values = StoredValues::parsed) {
  const std::string file = file_of(database);
  const Where table(file, "table optimizer_states");
  const std::int64_t last = head.summary.generations - 1;
  sqlite::Statement row(database, std::string("SELECT ") + state_columns +
                                      ", checksum FROM optimizer_states ORDER BY generation");
  LastState found;
  int rows = 0;
  while (row.step()) {
    ++rows;
    RowChecksum checksum;
    checksum.add_row(row, state_column_count);
    const std::int64_t generation = integer_at(row, 0, "generation", table);
    if (generation != last) {
      table.damaged("holds the state after generation " + std::to_string(generation) +
                    ", not only after the last committed one (" + std::to_string(last) + ")");
    }
    const Where where(file, "table optimizer_states, generation " + std::to_string(generation));
    found.generation = generation;
    if (values == StoredValues::parsed) found.state = state_at(row, 1, "state", where);
    if (text_at(row, state_column_count, "checksum", where) != checksum.hex()) {
      if (values == StoredValues::checksummed) throw ChecksumMismatch{};
      where.damaged("checksum mismatch: the state changed after it was committed");
    }
  }
  if (last >= 0 && rows == 0) {
    Where(file, "table optimizer_states, generation " + std::to_string(last))
        .damaged("the optimiser's state after the last committed generation is missing");
  }
  return found;
}

// Committed generations from one on, in order, each with its evaluations, parsed, numbered
// without gap and checked against its checksum (computed from the very rows read) before it
// is handed on. Two cursors, over generations and over evaluations, advance together.
class GenerationStream {
 public:
  GenerationStream(const sqlite::Database& database, const StoreHead& head, std::int64_t first,
                   StoredValues values = StoredValues::parsed)
      : head_(head),
        values_(head.checksums ? values : StoredValues::parsed),
        file_(file_of(database)),
        columns_(generation_columns(head.schema_version)),
        generations_(database, "SELECT " + columns_.names + (head.checksums ? ", checksum" : "") +
                                   " FROM generations WHERE generation >= ? ORDER BY generation"),
        evaluations_(database, std::string("SELECT ") + evaluation_columns +
                                   " FROM evaluations WHERE generation >= ? "
                                   "ORDER BY generation, candidate"),
        expected_(first) {
    generations_.bind(1, first);
    evaluations_.bind(1, first);
    evaluation_pending_ = evaluations_.step();
  }

  // The next generation into `record`; false after the last, once no evaluation is left over.
  bool next(GenerationRecord& record) {
    if (!generations_.step()) {
      if (evaluation_pending_) orphans(evaluation_generation());
      return false;
    }
    RowChecksum checksum;
    checksum.add_row(generations_, columns_.count);
    const std::int64_t evaluations = read_generation(record);
    while (evaluation_pending_ && evaluation_generation() < record.generation) {
      orphans(evaluation_generation());
    }
    std::int64_t read = 0;
    while (evaluation_pending_ && evaluation_generation() == record.generation) {
      checksum.add_row(evaluations_, evaluation_column_count);
      check_candidate(record.generation, read, evaluations);
      if (values_ == StoredValues::parsed) read_evaluation(record, read);
      ++read;
      evaluation_pending_ = evaluations_.step();
    }
    if (read != evaluations) {
      Where(file_, "table evaluations, generation " + std::to_string(record.generation))
          .damaged("candidate " + std::to_string(read) + " is missing: the generation has " +
                   std::to_string(read) + " of its " + std::to_string(evaluations) +
                   " evaluations");
    }
    if (head_.checksums && checksum.hex() != stored_checksum_) {
      if (values_ == StoredValues::checksummed) throw ChecksumMismatch{};
      Where(file_, "table generations, generation " + std::to_string(record.generation))
          .damaged(
              "checksum mismatch: a value of the generation or of one of its evaluations "
              "changed after it was committed");
    }
    ++expected_;
    return true;
  }

 private:
  std::int64_t evaluation_generation() const {
    return integer_at(evaluations_, 0, "generation", Where(file_, "table evaluations"));
  }

  [[noreturn]] void orphans(std::int64_t generation) const {
    Where(file_, "table generations, generation " + std::to_string(generation))
        .damaged("the row is missing, yet table evaluations holds evaluations of it");
  }

  // The generation's row; returns how many evaluations it says it has.
  std::int64_t read_generation(GenerationRecord& record) {
    const sqlite::Statement& row = generations_;
    const Where table(file_, "table generations");
    const std::int64_t number = integer_at(row, 0, "generation", table);
    if (number < expected_) {
      table.damaged("generation " + std::to_string(number) + " appears more than once");
    }
    if (number > expected_) {
      table.damaged("generation " + std::to_string(expected_) + " is missing (the next is " +
                    std::to_string(number) + ")");
    }
    const Where where(file_, "table generations, generation " + std::to_string(number));
    record = GenerationRecord{};
    record.generation = static_cast<int>(number);
    record.best_fitness = real_at(row, 1, "best_fitness", where);
    record.best_values = numbers_at(row, 2, "best_values", where);
    record.mean_fitness = real_at(row, 3, "mean_fitness", where);
    const std::int64_t evaluations = integer_at(row, 4, "evaluations", where);
    if (evaluations < 0) where.damaged("evaluations", "negative");
    if (row.type(5) != Type::real) where.damaged("wall_time_s", "not a number");
    record.wall_time_s = row.real(5);
    int column = 6;
    if (!state_once(head_))
      record.optimizer_state = state_at(row, column++, "optimizer_state", where);
    text_at(row, column++, "committed_at", where);
    if (has_timing(head_)) record.timing = timing_at(row, column, where);
    if (head_.checksums) stored_checksum_ = text_at(row, columns_.count, "checksum", where);
    return evaluations;
  }

  // The current evaluation row is candidate `expected` of `generation`'s `evaluations`.
  void check_candidate(int generation, std::int64_t expected, std::int64_t evaluations) const {
    const Where in_generation(file_, "table evaluations, generation " + std::to_string(generation));
    const std::int64_t candidate = integer_at(evaluations_, 1, "candidate", in_generation);
    if (candidate != expected) {
      in_generation.damaged("candidate " + std::to_string(expected) + " is missing (the next is " +
                            std::to_string(candidate) + ")");
    }
    if (candidate >= evaluations) {
      in_generation.damaged("candidate " + std::to_string(candidate) +
                            " is more than the generation's " + std::to_string(evaluations) +
                            " evaluations");
    }
  }

  void read_evaluation(GenerationRecord& owner, std::int64_t candidate) {
    const sqlite::Statement& row = evaluations_;
    const std::string generation = std::to_string(owner.generation);
    const Where where(file_, "table evaluations, generation " + generation + ", candidate " +
                                 std::to_string(candidate));
    EvaluationRecord record;
    record.generation = owner.generation;
    record.index = static_cast<std::size_t>(candidate);
    record.values = numbers_at(row, 2, "parameter_values", where);
    if (value_count_ && *value_count_ != record.values.size()) {
      where.damaged("parameter_values", std::to_string(record.values.size()) + " values, not " +
                                            std::to_string(*value_count_));
    }
    value_count_ = record.values.size();
    record.bits = text_at(row, 3, "bits", where);
    if (record.bits.find_first_not_of("01") != std::string::npos) {
      where.damaged("bits", "'" + record.bits + "' is not a bit string");
    }
    // A point an optimiser chose in the continuous space (a polish's, NLopt's, pagmo's) has
    // no bit string; every bit string of a run has one length.
    if (!record.bits.empty()) {
      if (bit_count_ && *bit_count_ != record.bits.size()) {
        where.damaged("bits", std::to_string(record.bits.size()) + " bits, not " +
                                  std::to_string(*bit_count_));
      }
      bit_count_ = record.bits.size();
    }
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

  const StoreHead& head_;
  StoredValues values_;
  std::string file_;
  Columns columns_;
  sqlite::Statement generations_;
  sqlite::Statement evaluations_;
  bool evaluation_pending_ = false;
  std::int64_t expected_;
  std::string stored_checksum_;
  std::optional<std::size_t> value_count_;
  std::optional<std::size_t> bit_count_;
};

// The run record is rewritten with every commit, from the same best solution as the
// generation's row.
void check_run_against_last(const sqlite::Database& database, const StoreHead& head,
                            const GenerationRecord* last) {
  const Where where(file_of(database), "table run");
  const RunSummary& summary = head.summary;
  if (last == nullptr) {
    if (summary.has_best) where.damaged("best_parameters", "set, but no generation is committed");
    return;
  }
  const std::string of_last = "generation " + std::to_string(last->generation) + "'s best";
  if (!summary.has_best) where.damaged("best_parameters", "missing, unlike " + of_last);
  if (!same_number(summary.best_fitness, last->best_fitness)) {
    where.damaged("best_fitness", "differs from " + of_last);
  }
  if (summary.best_parameters.size() != last->best_values.size()) {
    where.damaged("best_parameters", "another number of values than " + of_last);
  }
  const auto& names = head.run.parameter_names;
  if (names.size() != last->best_values.size()) return;  // spaces without config keys
  for (std::size_t i = 0; i < names.size(); ++i) {
    bool found = false;
    for (const auto& [name, value] : summary.best_parameters) {
      if (name == names[i]) found = same_number(value, last->best_values[i]);
    }
    if (!found) where.damaged("best_parameters", names[i] + " differs from " + of_last);
  }
}

// A failure to prepare or run this build's own statements on an intact file means the file
// no longer holds the layout it declares.
template <class Read>
auto refusing_damage(const Read& read) {
  try {
    return read();
  } catch (const sqlite::Error& e) {
    const int primary = e.code() & 0xff;
    if (e.is_damage() || primary == SQLITE_ERROR || primary == SQLITE_TOOBIG ||
        primary == SQLITE_MISMATCH || primary == SQLITE_RANGE) {
      throw BadStoreError(std::string("damaged run store: ") + e.what());
    }
    throw;
  }
}

StoreHead read_head(const sqlite::Database& database, FileCheck check) {
  const std::string file = file_of(database);
  check_file(database, check);
  if (pragma_integer(database, "application_id") != store_application_id) {
    throw BadStoreError(file + ": not an evocpg run store (PRAGMA application_id)");
  }
  StoreHead head;
  head.schema_version = pragma_integer(database, "user_version");
  if (head.schema_version > store_schema_version) {
    throw BadStoreError(file + ": written by a newer evocpg (store schema " +
                        std::to_string(head.schema_version) + "; this build reads up to " +
                        std::to_string(store_schema_version) + ")");
  }
  if (head.schema_version < oldest_store_schema_version) {
    throw BadStoreError(file + ": damaged run store: unknown store schema " +
                        std::to_string(head.schema_version));
  }
  head.checksums = head.schema_version >= 2;
  const Layout layout = layout_of(database);
  check_table(database, layout, "run", run_columns(head.schema_version).names, head.checksums);
  check_table(database, layout, "generations", generation_columns(head.schema_version).names,
              head.checksums);
  check_table(database, layout, "evaluations", evaluation_columns, false);
  if (state_once(head)) check_table(database, layout, "optimizer_states", state_columns, true);
  head.run = read_run(database, head);
  return head;
}

// What a whole read counted, against what the run record of schema 4 on says.
void check_totals(const sqlite::Database& database, const StoreHead& head,
                  const StoreTotals& counted) {
  const Where where(file_of(database), "table run");
  if (counted.generations != head.summary.generations) {
    where.damaged("generations", std::to_string(head.summary.generations) +
                                     ", yet the store holds " +
                                     std::to_string(counted.generations) + " generations");
  }
  if (counted.evaluations != static_cast<std::int64_t>(head.summary.evaluations)) {
    where.damaged("evaluations", std::to_string(head.summary.evaluations) +
                                     ", yet the generations hold " +
                                     std::to_string(counted.evaluations));
  }
  if (!same_number(counted.wall_time_s, head.wall_time_s)) {
    where.damaged("wall_time_s", "not the sum of the generations' wall times");
  }
}

StoreHead verify_whole(const sqlite::Database& database, FileCheck check,
                       const GenerationVisitor& visit) {
  StoreHead head = read_head(database, check);
  LastState last_state;
  if (state_once(head)) last_state = read_last_state(database, head);
  GenerationStream stream(database, head, 0);
  GenerationRecord record;
  GenerationRecord last;
  StoreTotals counted;
  while (stream.next(record)) {
    ++counted.generations;
    counted.evaluations += static_cast<std::int64_t>(record.evaluations.size());
    counted.wall_time_s += record.wall_time_s;
    if (record.generation == last_state.generation) record.optimizer_state = last_state.state;
    visit(record);
    last = std::move(record);
  }
  if (state_once(head)) {
    check_totals(database, head, counted);
  } else {
    head.summary.generations = static_cast<int>(counted.generations);
    head.summary.evaluations = static_cast<std::size_t>(counted.evaluations);
    head.wall_time_s = counted.wall_time_s;
  }
  check_run_against_last(database, head, counted.generations > 0 ? &last : nullptr);
  return head;
}

RecentContents read_recent_whole(const sqlite::Database& database, int generations) {
  RecentContents contents;
  std::deque<GenerationRecord> recent;
  contents.head = verify_whole(database, FileCheck::quick, [&](const GenerationRecord& g) {
    recent.push_back(g);
    if (static_cast<int>(recent.size()) > std::max(0, generations)) recent.pop_front();
  });
  contents.recent.assign(std::make_move_iterator(recent.begin()),
                         std::make_move_iterator(recent.end()));
  return contents;
}

// Schema 4 on: the run record says where the history ends, so only its end is read.
RecentContents read_recent_end(const sqlite::Database& database, int generations,
                               StoredValues values) {
  RecentContents contents;
  contents.head = read_head(database, FileCheck::none);
  const StoreHead& head = contents.head;
  const LastState last_state = read_last_state(database, head, values);
  const std::int64_t committed = head.summary.generations;
  sqlite::Statement max(database, "SELECT max(generation) FROM generations");
  max.step();
  const std::int64_t last = max.is_null(0) ? -1 : max.integer(0);
  if (last + 1 < committed) {
    Where(file_of(database), "table generations, generation " + std::to_string(committed - 1))
        .damaged("the row is missing, yet the run record counts " + std::to_string(committed) +
                 " generations");
  }
  if (last + 1 > committed) {
    Where(file_of(database), "table generations, generation " + std::to_string(last))
        .damaged("committed, yet the run record counts " + std::to_string(committed) +
                 " generations");
  }
  // The last generation at least, which the run record must agree with.
  const std::int64_t read = std::max(1, generations);
  GenerationStream stream(database, head, std::max<std::int64_t>(0, committed - read), values);
  GenerationRecord record;
  while (stream.next(record)) {
    if (record.generation == last_state.generation) record.optimizer_state = last_state.state;
    contents.recent.push_back(std::move(record));
  }
  check_run_against_last(database, head,
                         contents.recent.empty() ? nullptr : &contents.recent.back());
  if (static_cast<int>(contents.recent.size()) > generations) {
    contents.recent.erase(contents.recent.begin(),
                          contents.recent.end() - std::max(0, generations));
  }
  return contents;
}

}  // namespace

StoreHead verify_store(const sqlite::Database& database, FileCheck check,
                       const GenerationVisitor& visit) {
  return refusing_damage([&] { return verify_whole(database, check, visit); });
}

StoreContents load_store_contents(const sqlite::Database& database, FileCheck check) {
  StoreContents contents;
  contents.head = verify_store(
      database, check, [&](const GenerationRecord& g) { contents.generations.push_back(g); });
  contents.quarantines = refusing_damage(
      [&] { return load_quarantines(database, contents.head.summary.generations); });
  return contents;
}

RecentContents read_recent_contents(const sqlite::Database& database, int generations,
                                    StoredValues values) {
  return refusing_damage([&] {
    RecentContents contents = [&] {
      if (pragma_integer(database, "user_version") < first_schema_with_state_once) {
        return read_recent_whole(database, generations);
      }
      try {
        return read_recent_end(database, generations, values);
      } catch (const ChecksumMismatch&) {
        // Parsed, the first value that differs from what was written is named.
        return read_recent_end(database, generations, StoredValues::parsed);
      }
    }();
    contents.quarantines = load_quarantines(database, contents.head.summary.generations);
    return contents;
  });
}

}  // namespace evocpg::store

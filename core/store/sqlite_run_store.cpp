#include "core/store/sqlite_run_store.hpp"

#include <chrono>
#include <ctime>

#include "core/config/config_difference.hpp"
#include "core/json/json_number.hpp"
#include "core/store/bad_store_error.hpp"
#include "core/store/quarantine_records.hpp"
#include "core/store/run_reader.hpp"
#include "core/store/sqlite_transaction.hpp"
#include "core/store/store_schema.hpp"

namespace evocpg::store {

namespace {

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string json_numbers(const std::vector<double>& values) {
  nlohmann::json list = nlohmann::json::array();
  for (const double v : values) list.push_back(json_number(v));
  return list.dump();
}

void use_wal(sqlite::Database& database) {
  database.execute("PRAGMA journal_mode = WAL");
  // In WAL mode NORMAL survives any crash of the process; only a power cut may lose the last
  // generations, which a resume computes again identically.
  database.execute("PRAGMA synchronous = NORMAL");
  database.execute("PRAGMA foreign_keys = ON");
}

}  // namespace

std::unique_ptr<SqliteRunStore> SqliteRunStore::create(const std::filesystem::path& directory) {
  std::filesystem::create_directories(directory);
  RunLock lock(directory);
  if (holds_run(directory)) {
    throw BadStoreError(directory.string() +
                        " already holds a run; choose another --out, or continue it with "
                        "--resume (or evocpg resume " +
                        directory.string() + ")");
  }
  return std::unique_ptr<SqliteRunStore>(
      new SqliteRunStore(directory, std::move(lock), std::nullopt));
}

std::unique_ptr<SqliteRunStore> SqliteRunStore::open(const std::filesystem::path& directory) {
  // A directory without a run gets no lock file: the reader's refusal leaves it as it was.
  if (!holds_run(directory)) read_recent_generations(directory, 0);
  RunLock lock(directory);
  // Verified through a read-only connection first (under the lock, so no other writer
  // commits meanwhile), so a store refused here, or by begin() for another config, is left
  // exactly as it was. A store of an older layout is verified whole: its first commit
  // rewrites every checksum from the rows as they are.
  const RecentContents contents =
      read_recent_generations(directory, generations_verified_on_resume);
  StoredState stored;
  stored.config_hash = contents.head.run.config_hash;
  stored.config_yaml = contents.head.run.config_yaml;
  stored.config_source = contents.head.run.config_source;
  stored.schema_version = contents.head.schema_version;
  if (!contents.recent.empty()) {
    const GenerationRecord& last = contents.recent.back();
    stored.resume.emplace();
    stored.resume->generations = last.generation + 1;
    stored.resume->evaluations = contents.head.summary.evaluations;
    stored.resume->optimizer_state = last.optimizer_state;
    const std::string generation = std::to_string(last.generation);
    stored.resume->optimizer_state_place =
        stored.schema_version >= first_schema_with_state_once
            ? "table optimizer_states, generation " + generation + ": column state"
            : "table generations, generation " + generation + ": column optimizer_state";
  }
  auto store = std::unique_ptr<SqliteRunStore>(
      new SqliteRunStore(directory, std::move(lock), std::move(stored)));
  store->totals_ = {contents.head.summary.generations,
                    static_cast<std::int64_t>(contents.head.summary.evaluations),
                    contents.head.wall_time_s};
  return store;
}

SqliteRunStore::SqliteRunStore(std::filesystem::path directory, RunLock lock,
                               std::optional<StoredState> stored)
    : directory_(std::move(directory)), lock_(std::move(lock)), stored_(std::move(stored)) {}

std::optional<ResumePoint> SqliteRunStore::begin(const config::Config& config) {
  return stored_ ? continue_run(config) : create_run(config);
}

std::optional<ResumePoint> SqliteRunStore::create_run(const config::Config& config) {
  // Checked again: another process may have started a run here since create().
  if (holds_run(directory_)) {
    throw BadStoreError(directory_.string() + " already holds a run");
  }
  std::filesystem::create_directories(directory_);
  // Built beside its final name, in WAL mode already, and renamed into place, so a run killed
  // while creating its store leaves either no store or a complete one that readers accept.
  // Closing the only connection checkpoints the -wal into the file and removes it.
  const std::filesystem::path building = store_file(directory_).string() + ".new";
  for (const char* suffix : {"", "-journal", "-wal", "-shm"}) {
    std::filesystem::remove(building.string() + suffix);
  }
  {
    sqlite::Database database(building, sqlite::Database::Mode::create);
    use_wal(database);
    nlohmann::json names = nlohmann::json::array();
    for (const auto& parameter : config.parameters()) names.push_back(parameter.spec.name);
    sqlite::Transaction transaction(database);
    create_store_schema(database);
    sqlite::Statement insert(database,
                             "INSERT INTO run (id, config_hash, config_yaml, config_source, "
                             "objective, parameter_names, status, created_at, updated_at) "
                             "VALUES (1, ?, ?, ?, ?, ?, 'running', ?, ?)");
    const std::string now = utc_now();
    insert.bind(1, config.hash())
        .bind(2, config.to_yaml())
        .bind(3, config.source())
        .bind(4, config.text("objective"))
        .bind(5, names.dump())
        .bind(6, now)
        .bind(7, now);
    insert.run();
    store_run_checksum(database);
    transaction.commit();
  }
  std::filesystem::rename(building, store_file(directory_));
  database_.emplace(store_file(directory_), sqlite::Database::Mode::read_write);
  use_wal(*database_);
  prepare_statements();
  return std::nullopt;
}

// What makes `config` another than the run's, key by key; a stored config this build no
// longer reads tells only that.
std::string SqliteRunStore::differing_keys(const config::Config& config) const {
  try {
    const config::Config stored =
        config::Config::parse(stored_->config_yaml, stored_->config_source, {}, config.schema());
    const std::vector<config::ConfigDifference> differing = config::differences(stored, config);
    if (!differing.empty()) {
      return "; keys that change results differ:" +
             config::describe(differing, "the run", "this config");
    }
  } catch (const std::exception&) {
  }
  return " (this build reads the stored config differently)";
}

void SqliteRunStore::allow_larger_budget() {
  if (!stored_) throw BadStoreError(directory_.string() + ": no run to extend");
  if (stored_->schema_version != store_schema_version) {
    throw BadStoreError(store_file(directory_).string() + ": a store of layout " +
                        std::to_string(stored_->schema_version) +
                        " is extended only once a resume brought it to layout " +
                        std::to_string(store_schema_version));
  }
  larger_budget_allowed_ = true;
}

void SqliteRunStore::store_config(const config::Config& config) {
  sqlite::Transaction transaction(*database_);
  sqlite::Statement update(*database_,
                           "UPDATE run SET config_hash = ?, config_yaml = ?, status = 'running', "
                           "updated_at = ? WHERE id = 1");
  update.bind(1, config.hash()).bind(2, config.to_yaml()).bind(3, utc_now());
  update.run();
  store_run_checksum(*database_);
  transaction.commit();
  stored_->config_hash = config.hash();
}

std::optional<ResumePoint> SqliteRunStore::continue_run(const config::Config& config) {
  const std::string file = store_file(directory_).string();
  const bool extends = larger_budget_allowed_ && stored_->config_hash != config.hash();
  if (stored_->config_hash != config.hash() && !extends) {
    throw BadStoreError(file + ": the run was made with config " + stored_->config_hash + ", not " +
                        config.hash() + differing_keys(config));
  }
  // Only now, with the run known to be this one, may the store be written.
  database_.emplace(store_file(directory_), sqlite::Database::Mode::read_write);
  use_wal(*database_);
  prepare_statements();
  if (extends) store_config(config);
  return stored_->resume;
}

void SqliteRunStore::prepare_statements() {
  insert_generation_ = std::make_unique<sqlite::Statement>(
      *database_,
      "INSERT INTO generations (generation, best_fitness, best_values, mean_fitness, "
      "evaluations, wall_time_s, committed_at) VALUES (?, ?, ?, ?, ?, ?, ?)");
  insert_evaluation_ = std::make_unique<sqlite::Statement>(
      *database_,
      "INSERT INTO evaluations (generation, candidate, parameter_values, bits, fitness, status, "
      "reason, metrics, worker, wall_time_s) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  // A store of an older layout has neither the timing columns nor the state's table nor the
  // run's counts until its first commit upgrades it.
  if (!stored_ || stored_->schema_version >= store_schema_version) prepare_current_statements();
}

void SqliteRunStore::prepare_current_statements() {
  replace_state_ = std::make_unique<sqlite::Statement>(
      *database_, "INSERT INTO optimizer_states (generation, state) VALUES (?, ?)");
  update_run_ = std::make_unique<sqlite::Statement>(
      *database_,
      "UPDATE run SET status = ?, termination = ?, best_fitness = ?, best_parameters = ?, "
      "updated_at = ?, generations = ?, evaluations = ?, wall_time_s = ?, "
      "planned_generations = ? WHERE id = 1");
  update_timing_ = std::make_unique<sqlite::Statement>(
      *database_,
      "UPDATE generations SET dispatch_s = ?, queueing_s = ?, evaluation_s = ?, collection_s = ?, "
      "commit_s = ?, workers_seen = ?, tasks_resent = ?, backups_sent = ?, backups_won = ? "
      "WHERE generation = ?");
}

void SqliteRunStore::update_run(const RunSummary& summary, const StoreTotals& totals) {
  update_run_->bind(1, summary.status)
      .bind(2, summary.termination)
      .bind(5, utc_now())
      .bind(6, totals.generations)
      .bind(7, totals.evaluations)
      .bind(8, totals.wall_time_s)
      .bind(9, std::int64_t{summary.planned_generations});
  if (summary.has_best) {
    nlohmann::json parameters = nlohmann::json::object();
    for (const auto& [name, value] : summary.best_parameters) {
      parameters[name] = json_number(value);
    }
    update_run_->bind(3, summary.best_fitness).bind(4, parameters.dump());
  } else {
    update_run_->bind_null(3).bind_null(4);
  }
  update_run_->run();
  store_run_checksum(*database_);
}

void SqliteRunStore::upgrade_if_older() {
  // Deferred to the first write, so a resume refused before it leaves the store as it was.
  if (!stored_ || stored_->schema_version >= store_schema_version) return;
  upgrade_store_schema(*database_, stored_->schema_version, totals_);
  stored_->schema_version = store_schema_version;
  prepare_current_statements();
}

void SqliteRunStore::commit(const GenerationRecord& generation, const RunSummary& summary) {
  const auto start = std::chrono::steady_clock::now();
  sqlite::Transaction transaction(*database_);
  upgrade_if_older();
  insert_generation_->bind(1, std::int64_t{generation.generation})
      .bind(2, generation.best_fitness)
      .bind(3, json_numbers(generation.best_values))
      .bind(4, generation.mean_fitness)
      .bind(5, static_cast<std::int64_t>(generation.evaluations.size()))
      .bind(6, generation.wall_time_s)
      .bind(7, utc_now());
  insert_generation_->run();
  for (const auto& e : generation.evaluations) {
    nlohmann::json metrics = nlohmann::json::object();
    for (const auto& [name, value] : e.result.evaluation.metrics) {
      metrics[name] = json_number(value);
    }
    insert_evaluation_->bind(1, std::int64_t{e.generation})
        .bind(2, static_cast<std::int64_t>(e.index))
        .bind(3, json_numbers(e.values))
        .bind(4, e.bits)
        .bind(5, e.result.evaluation.fitness)
        .bind(6, to_string(e.result.evaluation.status))
        .bind(7, e.result.evaluation.reason)
        .bind(8, metrics.dump())
        .bind(9, e.result.worker)
        .bind(10, e.result.wall_time_s);
    insert_evaluation_->run();
  }
  if (generation.timing) {
    // commit_s covers the transaction's start, an upgrade of an older layout, and the inserts
    // of the generation and its evaluations: what grows with a generation. The checksums, the
    // run record and the COMMIT's write to disk come after what the row can hold.
    const BatchStats& batch = generation.timing->batch;
    const double commit_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    update_timing_->bind(1, batch.dispatch_s)
        .bind(2, batch.queueing_s)
        .bind(3, batch.evaluation_s)
        .bind(4, batch.collection_s)
        .bind(5, commit_s)
        .bind(6, std::int64_t{batch.workers_seen})
        .bind(7, std::int64_t{batch.tasks_resent})
        .bind(8, std::int64_t{batch.backups_sent})
        .bind(9, std::int64_t{batch.backups_won})
        .bind(10, std::int64_t{generation.generation});
    update_timing_->run();
    store_quarantines(*database_, generation.generation, batch.quarantines);
  }
  store_generation_checksum(*database_, generation.generation);
  // The state once: only what a resume continues from, the last committed generation's.
  database_->execute("DELETE FROM optimizer_states");
  replace_state_->bind(1, std::int64_t{generation.generation})
      .bind(2, generation.optimizer_state.dump());
  replace_state_->run();
  store_state_checksum(*database_, generation.generation);
  StoreTotals totals = totals_;
  ++totals.generations;
  totals.evaluations += static_cast<std::int64_t>(generation.evaluations.size());
  totals.wall_time_s += generation.wall_time_s;
  update_run(summary, totals);
  transaction.commit();
  totals_ = totals;
}

void SqliteRunStore::finish(const RunSummary& summary) {
  sqlite::Transaction transaction(*database_);
  upgrade_if_older();
  update_run(summary, totals_);
  transaction.commit();
}

}  // namespace evocpg::store

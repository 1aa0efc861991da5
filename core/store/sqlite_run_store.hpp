#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "core/store/run_lock.hpp"
#include "core/store/run_store.hpp"
#include "core/store/sqlite_database.hpp"
#include "core/store/sqlite_statement.hpp"

namespace evocpg::store {

// A run directory holding run.sqlite (WAL journal): the effective config and its hash, one
// row per committed generation with the optimiser state after it, one row per evaluation.
// Each commit() is one transaction, so a run killed at any instant loses at most the
// generation it was computing.
class SqliteRunStore final : public RunStore {
 public:
  // A new run in `directory`, created by begin(); throws BadStoreError when the directory
  // already holds one. Both take the directory's RunLock, held until this goes away: a
  // directory another process writes to is refused (BadStoreError naming that process).
  static std::unique_ptr<SqliteRunStore> create(const std::filesystem::path& directory);
  // The run already in `directory`, to continue it; throws BadStoreError when there is none
  // or it cannot be read. begin() then refuses a config of another hash.
  static std::unique_ptr<SqliteRunStore> open(const std::filesystem::path& directory);

  std::optional<ResumePoint> begin(const config::Config& config) override;
  void commit(const GenerationRecord& generation, const RunSummary& summary) override;
  void finish(const RunSummary& summary) override;

  const std::filesystem::path& directory() const { return directory_; }

 private:
  // What open() verified of an existing run: enough to refuse another config and continue.
  struct StoredState {
    std::string config_hash;
    int schema_version = 0;
    std::optional<ResumePoint> resume;
  };

  SqliteRunStore(std::filesystem::path directory, RunLock lock, std::optional<StoredState> stored);
  std::optional<ResumePoint> create_run(const config::Config& config);
  std::optional<ResumePoint> continue_run(const config::Config& config);
  void prepare_statements();
  void prepare_timing_statement();
  void update_run(const RunSummary& summary);
  void upgrade_if_older();

  std::filesystem::path directory_;
  RunLock lock_;                              // released after the database is closed
  std::optional<StoredState> stored_;         // none for a new run
  std::optional<sqlite::Database> database_;  // none until begin() opens or creates the store
  std::unique_ptr<sqlite::Statement> insert_generation_;
  std::unique_ptr<sqlite::Statement> insert_evaluation_;
  std::unique_ptr<sqlite::Statement> update_timing_;
  std::unique_ptr<sqlite::Statement> update_run_;
};

}  // namespace evocpg::store

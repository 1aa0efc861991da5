#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "core/store/run_lock.hpp"
#include "core/store/run_store.hpp"
#include "core/store/sqlite_database.hpp"
#include "core/store/sqlite_statement.hpp"
#include "core/store/store_schema.hpp"

namespace evocpg::store {

// What a resume verifies of a store of the current layout, besides the run record and the
// optimiser's state: the last generations with their evaluations, where a writer killed
// mid-commit would have left its marks. `evocpg check` verifies the rest.
inline constexpr int generations_verified_on_resume = 10;

// A run directory holding run.sqlite (WAL journal): the effective config and its hash, one
// row per committed generation, one row per evaluation, and the optimiser's state after the
// last committed generation. Each commit() is one transaction, so a run killed at any instant
// loses at most the generation it was computing.
class SqliteRunStore final : public RunStore {
 public:
  // A new run in `directory`, created by begin(); throws BadStoreError when the directory
  // already holds one. Both take the directory's RunLock, held until this goes away: a
  // directory another process writes to is refused (BadStoreError naming that process).
  static std::unique_ptr<SqliteRunStore> create(const std::filesystem::path& directory);
  // The run already in `directory`, to continue it; throws BadStoreError when there is none
  // or it cannot be read. begin() then refuses a config of another hash.
  static std::unique_ptr<SqliteRunStore> open(const std::filesystem::path& directory);

  // Lets begin() continue the opened run under a config of another hash: one whose keys differ
  // from the stored config's only in a budget the optimiser extends (the caller checked that).
  // begin() then stores that config as the run's, and the run as running again. Throws
  // BadStoreError for a store of an older layout, whose first commit rewrites it.
  void allow_larger_budget();

  std::optional<ResumePoint> begin(const config::Config& config) override;
  void commit(const GenerationRecord& generation, const RunSummary& summary) override;
  void finish(const RunSummary& summary) override;

  const std::filesystem::path& directory() const { return directory_; }

 private:
  // What open() verified of an existing run: enough to refuse another config and continue.
  struct StoredState {
    std::string config_hash;
    std::string config_yaml;
    std::string config_source;
    int schema_version = 0;
    std::optional<ResumePoint> resume;
  };

  SqliteRunStore(std::filesystem::path directory, RunLock lock, std::optional<StoredState> stored);
  std::optional<ResumePoint> create_run(const config::Config& config);
  std::optional<ResumePoint> continue_run(const config::Config& config);
  void prepare_statements();
  void prepare_current_statements();
  void update_run(const RunSummary& summary, const StoreTotals& totals);
  void upgrade_if_older();
  void store_config(const config::Config& config);
  std::string differing_keys(const config::Config& config) const;

  std::filesystem::path directory_;
  RunLock lock_;                              // released after the database is closed
  std::optional<StoredState> stored_;         // none for a new run
  StoreTotals totals_;                        // what the committed generations add up to
  std::optional<sqlite::Database> database_;  // none until begin() opens or creates the store
  std::unique_ptr<sqlite::Statement> insert_generation_;
  std::unique_ptr<sqlite::Statement> insert_evaluation_;
  std::unique_ptr<sqlite::Statement> update_timing_;
  std::unique_ptr<sqlite::Statement> replace_state_;
  std::unique_ptr<sqlite::Statement> update_run_;
  bool larger_budget_allowed_ = false;  // allow_larger_budget()
};

}  // namespace evocpg::store

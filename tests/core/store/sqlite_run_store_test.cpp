// The SQLite run store: what a commit holds, how it reads back, and what it refuses.
#include "core/store/sqlite_run_store.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/config/config.hpp"
#include "core/store/bad_store_error.hpp"
#include "core/store/run_reader.hpp"
#include "core/store/store_schema.hpp"
#include "run/evocpg_schema.hpp"
#include "tests/core/store/command.hpp"
#include "tests/core/store/run_history.hpp"
#include "tests/core/store/store_files.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

config::Config f1_config(const std::vector<std::string>& overrides = {}) {
  return config::Config::load(std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/f1.yaml", overrides,
                              evocpg::evocpg_schema());
}

store::GenerationRecord generation(int number) {
  store::GenerationRecord g;
  g.generation = number;
  g.best_fitness = 0.1 / (number + 1);
  g.best_values = {1.0 / 3.0, -2.5};
  g.mean_fitness = 0.7;
  g.wall_time_s = 0.01;
  g.optimizer_state = {{"generation", number + 1}, {"theta", {0.1, 0.2}}};
  store::GenerationTiming timing;
  timing.batch = {.dispatch_s = 0.001 * (number + 1),
                  .queueing_s = 0.25,
                  .evaluation_s = 1.0 / 3.0,
                  .collection_s = 0.002,
                  .workers_seen = 2 + number,
                  .tasks_resent = 1,
                  .backups_sent = 3,
                  .backups_won = 2,
                  .quarantines = {}};
  g.timing = timing;
  for (std::size_t i = 0; i < 3; ++i) {
    store::EvaluationRecord e;
    e.generation = number;
    e.index = i;
    e.values = {0.1 * static_cast<double>(i), std::nextafter(1.0, 2.0)};
    e.bits = "0101";
    e.result.evaluation.fitness = i == 2 ? HUGE_VAL : 0.5 + static_cast<double>(i);
    e.result.evaluation.status = i == 2 ? EvalStatus::no_oscillation : EvalStatus::ok;
    e.result.evaluation.reason = i == 2 ? "settles, \"flat\"" : "";
    e.result.evaluation.metrics = {{"period", 1.25}, {"odd", NAN}, {"far", -HUGE_VAL}};
    e.result.worker = "host-1";
    e.result.wall_time_s = 0.004;
    g.evaluations.push_back(e);
  }
  return g;
}

// The states generation() commits, of the first `generations`.
std::vector<nlohmann::json> states_of(int generations) {
  std::vector<nlohmann::json> states;
  for (int g = 0; g < generations; ++g) states.push_back(generation(g).optimizer_state);
  return states;
}

store::RunSummary summary(int generations, const std::string& status) {
  store::RunSummary s;
  s.status = status;
  s.generations = generations;
  s.evaluations = static_cast<std::size_t>(3 * generations);
  s.has_best = true;
  s.best_fitness = generation(generations - 1).best_fitness;  // the run's best is the last's
  s.best_parameters = {{"cpg.w1", 1.0 / 3.0}, {"cpg.w2", -2.5}};
  s.termination = status == "finished" ? "generation limit" : "";
  return s;
}

class Store : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("evocpg-store-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A finished run of two generations, its connection closed.
  void write_run() {
    auto store = store::SqliteRunStore::create(dir_);
    EXPECT_FALSE(store->begin(f1_config()).has_value());
    store->commit(generation(0), summary(1, "running"));
    store->commit(generation(1), summary(2, "running"));
    store->finish(summary(2, "finished"));
  }

  void write_run_fresh() {
    fs::remove_all(dir_);
    write_run();
  }

  void sql(const std::string& statement) const {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(store::store_file(dir_).c_str(), &db), SQLITE_OK);
    EXPECT_EQ(sqlite3_exec(db, statement.c_str(), nullptr, nullptr, nullptr), SQLITE_OK)
        << sqlite3_errmsg(db);
    sqlite3_close(db);
  }

  // The error opening the store for resuming gives; the store's bytes must not change.
  std::string refusal_of_resume(const config::Config& config) const {
    const std::string before = read_text(store::store_file(dir_));
    std::string message;
    try {
      auto store = store::SqliteRunStore::open(dir_);
      store->begin(config);
    } catch (const store::BadStoreError& e) {
      message = e.what();
    }
    EXPECT_EQ(read_text(store::store_file(dir_)), before) << "a refused store was modified";
    return message;
  }

  fs::path dir_;
};

TEST_F(Store, ReadsBackEveryCommittedValueBitForBit) {
  write_run();
  const store::RunReader reader(dir_);
  EXPECT_EQ(reader.run().config_hash, f1_config().hash());
  EXPECT_EQ(reader.run().objective, "f1");
  EXPECT_EQ(reader.run().parameter_names, (std::vector<std::string>{"cpg.w1", "cpg.w2"}));
  EXPECT_EQ(
      config::Config::parse(reader.run().config_yaml, "stored", {}, evocpg::evocpg_schema()).hash(),
      f1_config().hash());

  const auto history = reader.history();
  ASSERT_EQ(history.size(), 2u);
  const store::GenerationRecord expected = generation(1);
  const store::GenerationRecord& actual = history[1];
  EXPECT_EQ(actual.best_values, expected.best_values);
  EXPECT_EQ(actual.best_fitness, expected.best_fitness);
  // The state once: the last generation's, which a resume continues from.
  EXPECT_EQ(actual.optimizer_state, expected.optimizer_state);
  EXPECT_TRUE(history[0].optimizer_state.is_null()) << history[0].optimizer_state;
  ASSERT_EQ(actual.evaluations.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& a = actual.evaluations[i];
    const auto& e = expected.evaluations[i];
    EXPECT_EQ(a.values, e.values);
    EXPECT_EQ(a.bits, e.bits);
    EXPECT_EQ(a.result.evaluation.fitness, e.result.evaluation.fitness);
    EXPECT_EQ(a.result.evaluation.status, e.result.evaluation.status);
    EXPECT_EQ(a.result.evaluation.reason, e.result.evaluation.reason);
    EXPECT_EQ(a.result.evaluation.metrics.at("period"), 1.25);
    EXPECT_TRUE(std::isnan(a.result.evaluation.metrics.at("odd")));
    EXPECT_EQ(a.result.evaluation.metrics.at("far"), -HUGE_VAL);
    EXPECT_EQ(a.result.worker, "host-1");
  }
  const store::RunSummary s = reader.summary();
  EXPECT_EQ(s.status, "finished");
  EXPECT_EQ(s.generations, 2);
  EXPECT_EQ(s.evaluations, 6u);
  EXPECT_EQ(s.best_parameters, summary(2, "finished").best_parameters);
}

TEST_F(Store, StoresWhereEachGenerationsTimeWent) {
  auto store = store::SqliteRunStore::create(dir_);
  store->begin(f1_config());
  std::vector<double> commit_times;
  for (int g = 0; g < 3; ++g) {
    store::GenerationRecord record = generation(g);
    record.timing->commit_s = 99.0;  // the store measures its own
    if (g == 1) record.timing.reset();
    const auto start = std::chrono::steady_clock::now();
    store->commit(record, summary(g + 1, "running"));
    commit_times.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  const store::RunReader reader(dir_);
  ASSERT_EQ(reader.history().size(), 3u);
  EXPECT_FALSE(reader.history()[1].timing.has_value()) << "a commit without timing gained one";
  for (const int g : {0, 2}) {
    const auto& stored = reader.history()[static_cast<std::size_t>(g)].timing;
    ASSERT_TRUE(stored.has_value()) << g;
    const BatchStats expected = generation(g).timing->batch;
    EXPECT_EQ(stored->batch.dispatch_s, expected.dispatch_s);
    EXPECT_EQ(stored->batch.queueing_s, expected.queueing_s);
    EXPECT_EQ(stored->batch.evaluation_s, expected.evaluation_s);
    EXPECT_EQ(stored->batch.collection_s, expected.collection_s);
    EXPECT_EQ(stored->batch.workers_seen, expected.workers_seen);
    EXPECT_EQ(stored->batch.tasks_resent, expected.tasks_resent);
    EXPECT_EQ(stored->batch.backups_sent, expected.backups_sent);
    EXPECT_EQ(stored->batch.backups_won, expected.backups_won);
    // Part of the commit the test timed around it.
    EXPECT_GT(stored->commit_s, 0.0) << g;
    EXPECT_LE(stored->commit_s, commit_times[static_cast<std::size_t>(g)]) << g;
  }
  EXPECT_NO_THROW(store::RunReader(dir_, store::FileCheck::full));
}

TEST_F(Store, ATimingRecordedOnlyInPartIsRefused) {
  write_run();
  run_sql(store::store_file(dir_), "UPDATE generations SET commit_s = NULL WHERE generation = 1");
  EXPECT_THAT(refusal_of_resume(f1_config()),
              HasSubstr("table generations, generation 1: column commit_s: NULL, not a number"));
  write_run_fresh();
  run_sql(store::store_file(dir_), "UPDATE generations SET tasks_resent = -1 WHERE generation = 0");
  EXPECT_THAT(refusal_of_resume(f1_config()), HasSubstr("column tasks_resent: not a count"));
}

TEST_F(Store, IsAVersionedWalDatabase) {
  write_run();
  auto store = store::SqliteRunStore::open(dir_);
  store->begin(f1_config());
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(store::store_file(dir_).c_str(), &db), SQLITE_OK);
  auto pragma = [db](const char* sql) {
    sqlite3_stmt* statement = nullptr;
    sqlite3_prepare_v2(db, sql, -1, &statement, nullptr);
    sqlite3_step(statement);
    std::string value(reinterpret_cast<const char*>(sqlite3_column_text(statement, 0)));
    sqlite3_finalize(statement);
    return value;
  };
  EXPECT_EQ(pragma("PRAGMA journal_mode"), "wal");
  EXPECT_EQ(pragma("PRAGMA user_version"), std::to_string(store::store_schema_version));
  EXPECT_EQ(pragma("SELECT count(*) FROM evaluations WHERE generation = 1"), "3");
  sqlite3_close(db);
}

TEST_F(Store, ContinuesAfterTheLastCommittedGeneration) {
  {
    auto store = store::SqliteRunStore::create(dir_);
    store->begin(f1_config());
    store->commit(generation(0), summary(1, "running"));
    store->commit(generation(1), summary(2, "running"));
  }  // as if killed: no finish()
  auto store = store::SqliteRunStore::open(dir_);
  const auto resume = store->begin(f1_config({"evaluator.jobs=3"}));  // evaluator keys may differ
  ASSERT_TRUE(resume.has_value());
  EXPECT_EQ(resume->generations, 2);
  EXPECT_EQ(resume->evaluations, 6u);
  EXPECT_EQ(resume->optimizer_state, generation(1).optimizer_state);
  store->commit(generation(2), summary(3, "running"));
  EXPECT_EQ(store::RunReader(dir_).summary().generations, 3);
}

TEST_F(Store, AFailedCommitLeavesNoPartOfTheGeneration) {
  auto store = store::SqliteRunStore::create(dir_);
  store->begin(f1_config());
  store->commit(generation(0), summary(1, "running"));
  store::GenerationRecord broken = generation(1);
  broken.evaluations[2].index = 1;  // a duplicate candidate: the insert fails halfway
  EXPECT_THROW(store->commit(broken, summary(2, "running")), std::runtime_error);
  const store::RunReader reader(dir_);
  EXPECT_EQ(reader.history().size(), 1u);
  EXPECT_EQ(reader.summary().evaluations, 3u);
}

TEST_F(Store, RefusesToStartASecondRunInTheSameDirectory) {
  write_run();
  try {
    store::SqliteRunStore::create(dir_);
    FAIL() << "a second run was accepted";
  } catch (const store::BadStoreError& e) {
    EXPECT_THAT(e.what(), HasSubstr("already holds a run"));
  }
}

TEST_F(Store, RefusesAnotherConfigUntouched) {
  write_run();
  EXPECT_THAT(refusal_of_resume(f1_config({"seed=99"})), HasSubstr("the run was made with config"));
}

TEST_F(Store, RefusesAnEditedRunRecordUntouched) {
  write_run();
  sql("UPDATE run SET config_hash = '0123456789abcdef'");
  EXPECT_THAT(refusal_of_resume(f1_config()), HasSubstr("table run: checksum mismatch"));
}

TEST_F(Store, ReadsASchema2StoreWithoutTimingAndAddsItWhenResumed) {
  {
    auto store = store::SqliteRunStore::create(dir_);
    store->begin(f1_config());
    store->commit(generation(0), summary(1, "running"));
    store->commit(generation(1), summary(2, "running"));
  }
  const fs::path file = store::store_file(dir_);
  downgrade_to_schema_2(file, states_of(2));
  const std::string before = read_text(file);
  {
    const store::RunReader reader(dir_, store::FileCheck::full);
    EXPECT_EQ(reader.schema_version(), 2);
    EXPECT_TRUE(reader.checksums_verified());
    ASSERT_EQ(reader.history().size(), 2u);
    for (const auto& g : reader.history()) EXPECT_FALSE(g.timing.has_value());
  }
  EXPECT_EQ(read_text(file), before) << "reading changed a schema-2 store";
  // Its checksums are still verified: an edit is refused.
  run_sql(file, "UPDATE generations SET wall_time_s = 7 WHERE generation = 0");
  EXPECT_THROW(store::RunReader{dir_}, store::BadStoreError);
  run_sql(file, "UPDATE generations SET wall_time_s = 0.01 WHERE generation = 0");

  {
    auto store = store::SqliteRunStore::open(dir_);
    const auto resume = store->begin(f1_config());
    ASSERT_TRUE(resume.has_value());
    EXPECT_EQ(resume->generations, 2);
    store->commit(generation(2), summary(3, "running"));
  }
  const store::RunReader reader(dir_, store::FileCheck::full);
  EXPECT_EQ(reader.schema_version(), store::store_schema_version);
  ASSERT_EQ(reader.history().size(), 3u);
  EXPECT_FALSE(reader.history()[0].timing.has_value());
  EXPECT_FALSE(reader.history()[1].timing.has_value());
  ASSERT_TRUE(reader.history()[2].timing.has_value());
  EXPECT_EQ(reader.history()[2].timing->batch.workers_seen, 4);
  // The generations from before keep being under a checksum in the new layout.
  run_sql(file,
          "UPDATE generations SET dispatch_s = 0, queueing_s = 0, evaluation_s = 0, "
          "collection_s = 0, commit_s = 0, workers_seen = 1, tasks_resent = 0, backups_sent = 0, "
          "backups_won = 0 WHERE generation = 0");
  EXPECT_THAT(refusal_of_resume(f1_config()),
              HasSubstr("table generations, generation 0: checksum mismatch"));
}

TEST_F(Store, ReadsASchema1StoreAndGivesItChecksumsWhenResumed) {
  {
    auto store = store::SqliteRunStore::create(dir_);
    store->begin(f1_config());
    store->commit(generation(0), summary(1, "running"));
    store->commit(generation(1), summary(2, "running"));
  }
  const fs::path file = store::store_file(dir_);
  downgrade_to_schema_1(file, states_of(2));
  const std::string before = read_text(file);
  {
    const store::RunReader reader(dir_, store::FileCheck::full);
    EXPECT_EQ(reader.schema_version(), 1);
    EXPECT_FALSE(reader.checksums_verified());
    EXPECT_EQ(reader.history().size(), 2u);
  }
  EXPECT_EQ(read_text(file), before) << "reading changed a schema-1 store";

  auto store = store::SqliteRunStore::open(dir_);
  const auto resume = store->begin(f1_config());
  ASSERT_TRUE(resume.has_value());
  EXPECT_EQ(resume->generations, 2);
  store->commit(generation(2), summary(3, "running"));
  const store::RunReader reader(dir_);
  EXPECT_EQ(reader.schema_version(), store::store_schema_version);
  EXPECT_TRUE(reader.checksums_verified());
  EXPECT_EQ(reader.history().size(), 3u);
}

TEST_F(Store, ASchema1StoreIsStillVerifiedRowByRow) {
  write_run();
  const fs::path file = store::store_file(dir_);
  downgrade_to_schema_1(file, states_of(2));
  run_sql(file, "DELETE FROM evaluations WHERE generation = 1 AND candidate = 1");
  EXPECT_THAT(refusal_of_resume(f1_config()),
              HasSubstr("table evaluations, generation 1: candidate 1 is missing"));
}

TEST_F(Store, EveryCommittedValueIsUnderAChecksum) {
  write_run();
  const fs::path file = store::store_file(dir_);
  for (const std::string edit :
       {"UPDATE evaluations SET worker = 'host-2' WHERE generation = 0 AND candidate = 2",
        "UPDATE evaluations SET wall_time_s = 0.005 WHERE generation = 1 AND candidate = 0",
        "UPDATE generations SET committed_at = '2000-01-01T00:00:00Z' WHERE generation = 0",
        "UPDATE generations SET mean_fitness = 0.75 WHERE generation = 1",
        "UPDATE generations SET queueing_s = 0.5 WHERE generation = 1",
        "UPDATE generations SET workers_seen = 1 WHERE generation = 0",
        "UPDATE optimizer_states SET state = '{\"generation\": 3}'",
        "UPDATE run SET evaluations = 7", "UPDATE run SET termination = 'converged'"}) {
    write_run_fresh();
    run_sql(file, edit);
    EXPECT_THAT(refusal_of_resume(f1_config()), HasSubstr("checksum mismatch")) << edit;
    EXPECT_THROW(store::RunReader{dir_}, store::BadStoreError) << edit;
  }
}

TEST_F(Store, RefusesANewerSchemaUntouched) {
  write_run();
  sql("PRAGMA user_version = " + std::to_string(store::store_schema_version + 1));
  EXPECT_THAT(refusal_of_resume(f1_config()), HasSubstr("newer evocpg"));
  EXPECT_THROW(store::RunReader{dir_}, store::BadStoreError);
}

TEST_F(Store, RefusesATruncatedStoreUntouched) {
  write_run();
  const fs::path file = store::store_file(dir_);
  fs::resize_file(file, fs::file_size(file) / 2);
  EXPECT_THAT(refusal_of_resume(f1_config()), HasSubstr("damaged"));
  EXPECT_THROW(store::RunReader{dir_}, store::BadStoreError);
}

TEST_F(Store, RefusesACorruptedStoreUntouched) {
  write_run();
  const fs::path file = store::store_file(dir_);
  std::string bytes = read_text(file);
  for (std::size_t i = 4096; i < bytes.size(); i += 7) bytes[i] = static_cast<char>(0xa5);
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
  EXPECT_THAT(refusal_of_resume(f1_config()), HasSubstr("damaged"));

  std::ofstream(file, std::ios::binary | std::ios::trunc) << "not a database at all";
  EXPECT_THAT(refusal_of_resume(f1_config()), HasSubstr("damaged"));
}

// The JSON parser quotes what it read last, which can be most of a long column.
TEST_F(Store, AColumnThatIsNotJsonIsNamedInAShortMessage) {
  write_run();
  sql("UPDATE optimizer_states SET state = '{\"theta\": \"' || hex(zeroblob(4000)) || "
      "char(14) || '\"}' WHERE generation = 1");
  const std::string refusal = refusal_of_resume(f1_config());
  EXPECT_THAT(refusal, HasSubstr("table optimizer_states, generation 1: column state: not JSON"));
  EXPECT_LT(refusal.size(), 600u) << refusal;
}

// A run killed at any moment while it creates its store leaves either no store or one that is
// read and resumed. The kills are spread over twice the time a creation takes on this
// machine, measured first, so they cover it whatever the machine's speed; the last waits
// until the store is there.
TEST_F(Store, AKillWhileCreatingTheStoreLeavesNoStoreOrOneThatResumes) {
  using Clock = std::chrono::steady_clock;
  const config::Config config = f1_config();
  std::vector<Clock::duration> took;
  for (int i = 0; i < 5; ++i) {
    fs::remove_all(dir_);
    const auto start = Clock::now();
    store::SqliteRunStore::create(dir_)->begin(config);
    took.push_back(Clock::now() - start);
  }
  std::sort(took.begin(), took.end());
  const Clock::duration creation = took[took.size() / 2];

  constexpr int kills = 60;
  int with_store = 0;
  for (int k = 0; k < kills; ++k) {
    fs::remove_all(dir_);
    int created[2];
    ASSERT_EQ(::pipe(created), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      auto store = store::SqliteRunStore::create(dir_);
      store->begin(config);
      const char done = 1;
      (void)!::write(created[1], &done, 1);
      ::pause();  // the store stays open, as a run's does
      ::_exit(0);
    }
    ::close(created[1]);
    const bool last = k + 1 == kills;
    bool reported_created = false;
    if (last) {
      char byte = 0;
      reported_created = ::read(created[0], &byte, 1) == 1;
    } else {
      std::this_thread::sleep_for(creation * 2 * k / kills);
    }
    ::close(created[0]);
    ::kill(child, SIGKILL);
    ::waitpid(child, nullptr, 0);
    if (last) {
      ASSERT_TRUE(reported_created) << "the last child did not create its store";
    }
    const bool has_store = store::holds_run(dir_);
    if (last) {
      EXPECT_TRUE(has_store) << "the store the last child created is gone after its kill";
    }
    if (!has_store) continue;
    ++with_store;
    try {
      const store::RunReader reader(dir_);
      EXPECT_TRUE(reader.history().empty());
      auto store = store::SqliteRunStore::open(dir_);
      EXPECT_FALSE(store->begin(config).has_value());
    } catch (const std::exception& e) {
      ADD_FAILURE() << "killed " << k << "/" << kills << " of the way through twice the "
                    << std::chrono::duration<double, std::milli>(creation).count()
                    << " ms a creation takes: " << e.what();
    }
  }
  RecordProperty("kills_that_left_a_store", with_store);
}

TEST_F(Store, SaysWhenADirectoryHoldsNoRun) {
  try {
    store::RunReader reader(dir_);
    FAIL() << "read a run from nothing";
  } catch (const store::BadStoreError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no run here"));
  }
}

}  // namespace
}  // namespace evocpg::testing

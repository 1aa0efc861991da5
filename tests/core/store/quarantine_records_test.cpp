// The workers evaluator.verify quarantined, as the run store records them: read back with
// their generation, absent from stores that never had one, and refused when edited.
#include "core/store/quarantine_records.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "core/config/config.hpp"
#include "core/store/bad_store_error.hpp"
#include "core/store/run_reader.hpp"
#include "core/store/sqlite_run_store.hpp"
#include "core/store/store_schema.hpp"
#include "run/evocpg_schema.hpp"
#include "tests/core/store/command.hpp"
#include "tests/core/store/store_files.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class QuarantineRecords : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = fresh_test_directory("evocpg-quarantines"); }
  void TearDown() override { fs::remove_all(dir_); }

  static store::GenerationRecord generation(int number, std::vector<WorkerQuarantine> quarantines) {
    store::GenerationRecord g;
    g.generation = number;
    g.best_values = {0.5, -0.5};
    g.optimizer_state = {{"generation", number + 1}};
    for (std::size_t i = 0; i < 2; ++i) {
      store::EvaluationRecord e;
      e.generation = number;
      e.index = i;
      e.values = {0.5, -0.5};
      e.bits = "01";
      e.result.worker = "host-1-2-ab";
      g.evaluations.push_back(e);
    }
    store::GenerationTiming timing;
    timing.batch.quarantines = std::move(quarantines);
    g.timing = timing;
    return g;
  }

  void write_run(std::vector<WorkerQuarantine> in_first) {
    auto store = store::SqliteRunStore::create(dir_);
    store->begin(config::Config::load(std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/f1.yaml", {},
                                      evocpg::evocpg_schema()));
    store::RunSummary summary;
    summary.status = "running";
    summary.has_best = true;
    summary.best_parameters = {{"cpg.w1", 0.5}, {"cpg.w2", -0.5}};
    summary.generations = 1;
    summary.evaluations = 2;
    store->commit(generation(0, std::move(in_first)), summary);
    summary.generations = 2;
    summary.evaluations = 4;
    store->commit(generation(1, {}), summary);
  }

  fs::path dir_;
};

TEST_F(QuarantineRecords, AreReadBackWithTheirGeneration) {
  write_run({{"host-9-3-cd", 1, "task 2: fitness 1 against 2 (the master's)"},
             {"host-8-4-ef", 0, "task 1: status ok against failed (the master's)"}});
  const store::RunReader reader(dir_);
  ASSERT_EQ(reader.quarantines().size(), 2u);
  // In (generation, worker) order.
  EXPECT_EQ(reader.quarantines()[0].worker, "host-8-4-ef");
  EXPECT_EQ(reader.quarantines()[0].candidate, 0u);
  EXPECT_EQ(reader.quarantines()[1].generation, 0);
  EXPECT_EQ(reader.quarantines()[1].worker, "host-9-3-cd");
  EXPECT_EQ(reader.quarantines()[1].candidate, 1u);
  EXPECT_EQ(reader.quarantines()[1].detail, "task 2: fitness 1 against 2 (the master's)");
  EXPECT_EQ(reader.history().size(), 2u);
}

TEST_F(QuarantineRecords, AStoreWithoutAnyHasTheLayoutItAlwaysHad) {
  write_run({});
  const store::RunReader reader(dir_);
  EXPECT_TRUE(reader.quarantines().empty());
  EXPECT_EQ(reader.schema_version(), store::store_schema_version);
  EXPECT_THROW(run_sql(store::store_file(dir_), "SELECT 1 FROM quarantines"), std::runtime_error)
      << "the table exists";
}

TEST_F(QuarantineRecords, AnEditedRowIsRefusedNamingItsGeneration) {
  for (const std::string edit :
       {"UPDATE quarantines SET detail = 'nothing'", "UPDATE quarantines SET candidate = 0",
        "UPDATE quarantines SET worker = 'someone-else'"}) {
    fs::remove_all(dir_);
    write_run({{"host-9-3-cd", 1, "task 2: fitness 1 against 2 (the master's)"}});
    run_sql(store::store_file(dir_), edit);
    try {
      const store::RunReader reader(dir_);
      ADD_FAILURE() << edit << ": accepted";
    } catch (const store::BadStoreError& e) {
      EXPECT_THAT(e.what(), HasSubstr("table quarantines, generation 0")) << edit;
      EXPECT_THAT(e.what(), HasSubstr("checksum")) << edit;
    }
  }
  fs::remove_all(dir_);
  write_run({{"host-9-3-cd", 1, "task 2"}});
  run_sql(store::store_file(dir_), "UPDATE quarantines SET candidate = 'one'");
  EXPECT_THROW(store::RunReader{dir_}, store::BadStoreError);
}

}  // namespace
}  // namespace evocpg::testing

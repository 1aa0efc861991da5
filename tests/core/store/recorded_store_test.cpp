// A store of schema 3, the layout before the optimiser's state was kept once, as evocpg wrote
// it (tests/core/store/recorded/dejong_f1-schema3-interrupted.sqlite: De Jong F1,
// qea.generations=8, interrupted after 4 generations): it is read, exported and resumed, and its
// first commit brings it to the current layout.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "core/store/sqlite_database.hpp"
#include "core/store/sqlite_statement.hpp"
#include "core/store/store_schema.hpp"
#include "tests/core/store/cli_fixture.hpp"
#include "tests/core/store/command.hpp"
#include "tests/core/store/run_history.hpp"
#include "tests/core/store/store_files.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class RecordedStore : public CliFixture {
 protected:
  RecordedStore() : CliFixture("evocpg-recorded-store") {}

  // The recorded store in a run directory of its own.
  fs::path recorded_run(const std::string& name) const {
    const fs::path run = dir_ / name;
    fs::create_directories(run);
    fs::copy_file(fs::path(EVOCPG_SOURCE_DIR) / "tests/core/store/recorded" /
                      "dejong_f1-schema3-interrupted.sqlite",
                  store::store_file(run));
    return run;
  }

  // generations.csv and evaluations.csv of `run` without wall times and worker names, the
  // first `generations` generations.
  std::vector<std::vector<std::string>> exported(const fs::path& run, int generations,
                                                 const std::string& file) {
    const fs::path csv = dir_ / (run.filename().string() + "-csv");
    EXPECT_EQ(evocpg({"export", run.string(), "--csv", csv.string()}), 0) << read_text(log());
    std::vector<std::vector<std::string>> rows;
    std::vector<bool> keep;
    for (const auto& row : read_csv(csv / file)) {
      if (keep.empty()) {
        for (const std::string& name : row)
          keep.push_back(name != "wall_time_s" && name != "worker");
      } else if (std::stoi(row.at(0)) >= generations) {
        continue;
      }
      std::vector<std::string> kept;
      for (std::size_t i = 0; i < row.size(); ++i) {
        if (keep.at(i)) kept.push_back(row[i]);
      }
      rows.push_back(kept);
    }
    return rows;
  }
};

std::set<std::string> columns_of(const fs::path& file, const std::string& table) {
  const auto database = store::sqlite::Database::read_only(file, "");
  store::sqlite::Statement row(database, "SELECT name FROM pragma_table_info(?)");
  row.bind(1, table);
  std::set<std::string> columns;
  while (row.step()) columns.insert(row.text(0));
  return columns;
}

std::int64_t count_of(const fs::path& file, const std::string& table) {
  const auto database = store::sqlite::Database::read_only(file, "");
  store::sqlite::Statement row(database, "SELECT count(*) FROM " + table);
  row.step();
  return row.integer(0);
}

TEST_F(RecordedStore, OfSchema3IsReadExportedAndResumedToTheUninterruptedRun) {
  const fs::path run = recorded_run("recorded");
  const fs::path file = store::store_file(run);
  const auto before = directory_contents(run);

  ASSERT_EQ(evocpg({"check", run.string()}), 0) << read_text(log());
  EXPECT_THAT(read_text(log()), HasSubstr("schema 3"));
  ASSERT_EQ(evocpg({"status", "--json", run.string()}), 0) << read_text(log());
  const nlohmann::json status = nlohmann::json::parse(read_text(log()));
  EXPECT_EQ(status.at("state"), "interrupted");
  EXPECT_EQ(status.at("generations"), 4);
  EXPECT_EQ(status.at("planned_generations"), 9);
  ASSERT_EQ(evocpg({"show", run.string()}), 0) << read_text(log());
  EXPECT_THAT(read_text(log()), HasSubstr("generations  4"));

  // What the current build computes of the same config, uninterrupted.
  const fs::path uninterrupted = dir_ / "uninterrupted";
  ASSERT_EQ(evocpg({"run", std::string(EVOCPG_SOURCE_DIR) + "/configs/benchmarks/dejong_f1.yaml",
                    "qea.generations=8", "--jobs", "1", "--out", uninterrupted.string()}),
            0)
      << read_text(log());
  EXPECT_EQ(exported(run, 4, "generations.csv"), exported(uninterrupted, 4, "generations.csv"));
  EXPECT_EQ(exported(run, 4, "evaluations.csv"), exported(uninterrupted, 4, "evaluations.csv"));
  // Every generation's recorded state is the one the optimiser computes again.
  const nlohmann::json recorded_history = run_history(run);
  ASSERT_EQ(recorded_history.size(), 4u);
  EXPECT_EQ(directory_contents(run), before) << "a reader changed the recorded store";

  ASSERT_EQ(evocpg({"resume", run.string(), "--jobs", "1"}), 0) << read_text(log());
  EXPECT_THAT(read_text(log()), HasSubstr("finished after 9 generations"));
  EXPECT_EQ(run_history(run), run_history(uninterrupted));
  EXPECT_EQ(run_summary(run), run_summary(uninterrupted));

  // Its first commit brought it to the current layout: the state once, the counts in the run
  // record, every checksum over the new columns.
  ASSERT_EQ(evocpg({"check", run.string()}), 0) << read_text(log());
  EXPECT_THAT(read_text(log()), HasSubstr("schema " + std::to_string(store::store_schema_version)));
  EXPECT_FALSE(columns_of(file, "generations").count("optimizer_state"));
  EXPECT_EQ(count_of(file, "optimizer_states"), 1);
  EXPECT_TRUE(columns_of(file, "run").count("evaluations"));
}

}  // namespace
}  // namespace evocpg::testing

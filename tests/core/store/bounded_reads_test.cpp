// Long runs: `status`, `show` and `resume` read the run record, the optimiser's state and the
// last generations, nothing older, while `check` and `export` read everything; and a long
// run resumed equals the uninterrupted one.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/store/sqlite_database.hpp"
#include "core/store/sqlite_statement.hpp"
#include "core/store/store_schema.hpp"
#include "run/evocpg_schema.hpp"
#include "tests/core/store/cli_fixture.hpp"
#include "tests/core/store/command.hpp"
#include "tests/core/store/interrupted_run.hpp"
#include "tests/core/store/run_history.hpp"
#include "tests/core/store/store_files.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string dejong_f1() {
  return std::string(EVOCPG_SOURCE_DIR) + "/configs/benchmarks/dejong_f1.yaml";
}

config::Config dejong_f1_config(int planned_generations) {
  return config::Config::load(
      dejong_f1(), {"qea.generations=" + std::to_string(planned_generations)}, evocpg_schema());
}

class BoundedReads : public CliFixture {
 protected:
  BoundedReads() : CliFixture("evocpg-bounded-reads") {}
};

// The pages of `table`'s b-tree leaves, in key order (dbstat walks the tree in order).
std::vector<std::int64_t> leaf_pages(const fs::path& file, const std::string& table) {
  const auto database = store::sqlite::Database::read_only(file, "");
  store::sqlite::Statement row(database,
                               "SELECT pageno FROM dbstat WHERE name = ? AND pagetype = 'leaf' "
                               "ORDER BY path");
  row.bind(1, table);
  std::vector<std::int64_t> pages;
  while (row.step()) pages.push_back(row.integer(0));
  return pages;
}

std::int64_t page_size(const fs::path& file) {
  const auto database = store::sqlite::Database::read_only(file, "");
  store::sqlite::Statement row(database, "PRAGMA page_size");
  row.step();
  return row.integer(0);
}

// Overwrites the leaves of generations and evaluations that hold the first half of the
// history: no SQLite read of them gets past its page header.
void make_old_rows_unreadable(const fs::path& file) {
  const std::int64_t size = page_size(file);
  std::vector<std::int64_t> unreadable;
  for (const std::string table : {"generations", "evaluations"}) {
    const std::vector<std::int64_t> leaves = leaf_pages(file, table);
    ASSERT_GE(leaves.size(), 8u) << table << ": too few pages to damage half of them";
    unreadable.insert(unreadable.end(), leaves.begin(), leaves.begin() + leaves.size() / 2);
  }
  std::fstream bytes(file, std::ios::in | std::ios::out | std::ios::binary);
  const std::string garbage(static_cast<std::size_t>(size), '\xa5');
  for (const std::int64_t page : unreadable) {
    bytes.seekp((page - 1) * size);
    bytes.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
  }
  ASSERT_TRUE(bytes.flush()) << file;
}

TEST_F(BoundedReads, StatusShowAndResumeAnswerWhileTheOldRowsAreUnreadable) {
  const fs::path run = dir_ / "run";
  run_interrupted(run, dejong_f1_config(400), 300);
  const fs::path file = store::store_file(run);
  ASSERT_EQ(evocpg({"check", run.string()}), 0) << read_text(log());
  make_old_rows_unreadable(file);

  // What reads everything refuses the store, naming it.
  EXPECT_EQ(evocpg({"check", run.string()}), 2) << read_text(log());
  EXPECT_THAT(read_text(log()), HasSubstr("run.sqlite"));
  EXPECT_EQ(evocpg({"export", run.string(), "--csv", (dir_ / "csv").string()}), 2)
      << read_text(log());

  ASSERT_EQ(evocpg({"status", "--json", run.string()}), 0) << read_text(log());
  const nlohmann::json status = nlohmann::json::parse(read_text(log()));
  EXPECT_EQ(status.at("state"), "interrupted");
  EXPECT_EQ(status.at("generations"), 300);
  EXPECT_EQ(status.at("planned_generations"), 401);
  EXPECT_EQ(status.at("evaluations"), 300 * 30);
  EXPECT_GT(status.at("evaluations_per_s").get<double>(), 0.0);
  EXPECT_TRUE(status.at("eta_s").is_null()) << "an ETA for a run that no longer runs";

  ASSERT_EQ(evocpg({"show", "--json", run.string()}), 0) << read_text(log());
  EXPECT_EQ(nlohmann::json::parse(read_text(log())).at("generations"), 300);
  ASSERT_EQ(evocpg({"show", "--last", "5", run.string()}), 0) << read_text(log());
  const std::string shown = read_text(log());
  EXPECT_THAT(shown, HasSubstr("the last 5 of 300 generations"));
  EXPECT_THAT(shown, HasSubstr("\n    299 "));
  EXPECT_THAT(shown, ::testing::Not(HasSubstr("\n    294 ")));
  // Listing every generation reads them all.
  EXPECT_EQ(evocpg({"show", "--all", run.string()}), 2) << read_text(log());

  ASSERT_EQ(evocpg({"resume", run.string(), "--jobs", "1"}), 0) << read_text(log());
  EXPECT_THAT(read_text(log()), HasSubstr("finished after 401 generations"));
  ASSERT_EQ(evocpg({"status", "--json", run.string()}), 0) << read_text(log());
  EXPECT_EQ(nlohmann::json::parse(read_text(log())).at("state"), "finished");
}

TEST_F(BoundedReads, AResumedLongRunEqualsTheUninterruptedRun) {
  const fs::path resumed = dir_ / "resumed";
  run_interrupted(resumed, dejong_f1_config(600), 450);
  ASSERT_EQ(evocpg({"resume", resumed.string(), "--jobs", "1"}), 0) << read_text(log());
  const fs::path uninterrupted = dir_ / "uninterrupted";
  ASSERT_EQ(evocpg({"run", dejong_f1(), "qea.generations=600", "--jobs", "2", "--out",
                    uninterrupted.string()}),
            0)
      << read_text(log());
  const nlohmann::json history = run_history(uninterrupted);
  ASSERT_EQ(history.size(), 601u);
  EXPECT_EQ(run_history(resumed), history);
  EXPECT_EQ(run_summary(resumed), run_summary(uninterrupted));
  ASSERT_EQ(evocpg({"check", resumed.string()}), 0) << read_text(log());
}

}  // namespace
}  // namespace evocpg::testing

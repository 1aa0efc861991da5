// Results as they were recorded before the code computing them last changed shape: Table I's
// QEA run, the optimiser comparison on f1, De Jong F2 and the knapsack (every optimiser), and
// the smoke f2 optimisation over DDS workers and over local threads. A change that only moves
// code must reproduce them bit for bit. A change meant to alter results re-records them
// (EVOCPG_RECORD_RESULTS=DIR writes what this build computes into DIR/<name>.json, to be
// copied over tests/experiments/cli/recorded/) and says in its commit why each result moved.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/store/sqlite_database.hpp"
#include "core/store/sqlite_statement.hpp"
#include "core/store/store_checksums.hpp"
#include "tests/core/store/command.hpp"
#include "tests/core/store/run_history.hpp"
#include "tests/core/store/store_files.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;

std::string digest(std::string_view bytes) {
  store::RowChecksum checksum;
  checksum.add_bytes(bytes);
  return checksum.hex();
}

std::string config_hash(const fs::path& run) {
  const auto database = store::sqlite::Database::read_only(run / "run.sqlite", "");
  store::sqlite::Statement row(database, "SELECT config_hash FROM run");
  return row.step() ? row.text(0) : "";
}

// What a run store holds, less worker names and wall times: the summary in full, and the
// history (every generation's optimiser state and evaluation) as a digest.
nlohmann::json stored_run(const fs::path& run) {
  return {{"summary", run_summary(run)},
          {"config_hash", config_hash(run)},
          {"history", digest(run_history(run).dump())}};
}

// A CSV file's rows without the named columns (those of wall times).
nlohmann::json csv_without(const fs::path& file, const std::vector<std::string>& dropped) {
  const auto rows = read_csv(file);
  std::vector<bool> keep;
  for (const std::string& name : rows.at(0)) {
    keep.push_back(std::find(dropped.begin(), dropped.end(), name) == dropped.end());
  }
  nlohmann::json kept = nlohmann::json::array();
  for (const auto& row : rows) {
    nlohmann::json cells = nlohmann::json::array();
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (keep.at(i)) cells.push_back(row[i]);
    }
    kept.push_back(cells);
  }
  return kept;
}

class RecordedResults : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = fresh_test_directory("evocpg-recorded"); }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  void evocpg(const std::vector<std::string>& arguments) const {
    const fs::path log = dir_ / "evocpg.log";
    ASSERT_EQ(run_evocpg(arguments, log), 0) << read_text(log);
  }

  // Compares with the recording, key by key so a failure names what moved; or records.
  static void expect_recorded(const std::string& name, const nlohmann::json& computed) {
    if (const char* record = std::getenv("EVOCPG_RECORD_RESULTS")) {
      std::ofstream(fs::path(record) / (name + ".json")) << computed.dump(2) << '\n';
      return;
    }
    const fs::path file =
        fs::path(EVOCPG_SOURCE_DIR) / "tests/experiments/cli/recorded" / (name + ".json");
    const nlohmann::json recorded = nlohmann::json::parse(read_text(file));
    EXPECT_EQ(recorded.size(), computed.size()) << name;
    for (const auto& [key, value] : recorded.items()) {
      ASSERT_TRUE(computed.contains(key)) << name << ": " << key;
      EXPECT_EQ(computed.at(key), value) << name << ": " << key;
    }
  }

  fs::path dir_;
};

TEST_F(RecordedResults, Table1) {
  const fs::path out = dir_ / "paper";
  evocpg({"experiment", "table1", "--seeds", "1", "--workers", "2", "--out", out.string()});
  const nlohmann::json summary = nlohmann::json::parse(read_text(out / "summary.json"));
  expect_recorded("table1", {{"summary", summary.at("table1")},
                             {"seed-1", stored_run(out / "table1" / "runs" / "seed-1")}});
}

TEST_F(RecordedResults, ComparisonOfEveryOptimiserOnF1DeJongF2AndTheKnapsack) {
  const fs::path out = dir_ / "compare";
  evocpg({"experiment", "compare", "--seeds", "1", "--problems", "f1,dejong2,knapsack", "--out",
          out.string()});
  nlohmann::json computed = nlohmann::json::object();
  for (const std::string problem : {"f1", "dejong2", "knapsack"}) {
    nlohmann::json runs = nlohmann::json::object();
    for (const auto& optimizer : fs::directory_iterator(out / "runs" / problem)) {
      nlohmann::json run = nlohmann::json::parse(read_text(optimizer.path() / "seed-1.json"));
      run.erase("wall_time_s");
      runs[optimizer.path().filename().string()] = digest(run.dump());
    }
    computed[problem] = {
        {"summary", csv_without(out / (problem + "_summary.csv"), {"median_wall_time_s"})},
        {"curves", digest(read_text(out / (problem + "_curves.csv")))},
        {"runs", runs}};
  }
  expect_recorded("compare", computed);
}

// Over DDS workers and over local threads, the same run: one recording for both.
TEST_F(RecordedResults, SmokeF2OverDdsWorkersAndLocalThreads) {
  const std::string config = std::string(EVOCPG_SOURCE_DIR) + "/configs/smoke.yaml";
  const std::string domain = "evaluator.domain=" + std::to_string(use_loopback_domain());
  evocpg({"run", config, domain, "--out", (dir_ / "dds").string()});
  evocpg(
      {"run", config, "evaluator.kind=local", "--jobs", "2", "--out", (dir_ / "local").string()});
  const nlohmann::json dds = stored_run(dir_ / "dds");
  EXPECT_EQ(stored_run(dir_ / "local"), dds);
  expect_recorded("smoke", dds);
}

// The same optimisation in MuJoCo: bit-identical over DDS workers, over two local threads
// and over one. (The recording is of Debian's MuJoCo 2.2.2.)
TEST_F(RecordedResults, SmokeF2InMujocoOverDdsWorkersAndLocalThreads) {
  const std::string config = std::string(EVOCPG_SOURCE_DIR) + "/configs/smoke.yaml";
  const std::string domain = "evaluator.domain=" + std::to_string(use_loopback_domain());
  evocpg({"run", config, "sim.engine=mujoco", domain, "--out", (dir_ / "dds").string()});
  evocpg({"run", config, "sim.engine=mujoco", "evaluator.kind=local", "--jobs", "2", "--out",
          (dir_ / "local").string()});
  evocpg({"run", config, "sim.engine=mujoco", "evaluator.kind=local", "--jobs", "1", "--out",
          (dir_ / "serial").string()});
  const nlohmann::json dds = stored_run(dir_ / "dds");
  EXPECT_EQ(stored_run(dir_ / "local"), dds);
  EXPECT_EQ(stored_run(dir_ / "serial"), dds);
  // Another engine, another walk: not Bullet's recorded history.
  const nlohmann::json bullet = nlohmann::json::parse(
      read_text(fs::path(EVOCPG_SOURCE_DIR) / "tests/experiments/cli/recorded/smoke.json"));
  EXPECT_NE(dds.at("history"), bullet.at("history"));
  expect_recorded("smoke_mujoco", dds);
}

}  // namespace
}  // namespace evocpg::testing

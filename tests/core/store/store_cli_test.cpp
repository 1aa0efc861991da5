// The run store through the command line: refusing, resuming, showing and exporting.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/store/store_schema.hpp"
#include "tests/core/store/command.hpp"
#include "tests/core/store/run_history.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class StoreCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = fresh_test_directory("evocpg-store-cli"); }
  void TearDown() override { fs::remove_all(dir_); }

  int evocpg(const std::vector<std::string>& arguments) {
    fs::remove(log());
    return run_evocpg(arguments, log());
  }
  fs::path log() const { return dir_ / "evocpg.log"; }
  static std::string f1() { return std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/f1.yaml"; }

  fs::path dir_;
};

TEST_F(StoreCli, RunIntoARunRefusesUnlessResumeAndResumeNeedsTheSameConfig) {
  const fs::path run = dir_ / "run";
  ASSERT_EQ(evocpg({"run", f1(), "qea.generations=3", "--out", run.string()}), 0);
  const std::string stored = read_text(store::store_file(run));

  EXPECT_EQ(evocpg({"run", f1(), "qea.generations=3", "--out", run.string()}), 2);
  EXPECT_THAT(read_text(log()), HasSubstr("already holds a run"));

  EXPECT_EQ(evocpg({"run", f1(), "qea.generations=3", "seed=4", "--out", run.string(), "--resume"}),
            2);
  EXPECT_THAT(read_text(log()), HasSubstr("the run was made with config"));
  EXPECT_EQ(read_text(store::store_file(run)), stored);

  // Same config, another evaluator setting: accepted, and nothing is left to do.
  EXPECT_EQ(evocpg({"run", f1(), "qea.generations=3", "evaluator.jobs=1", "--out", run.string(),
                    "--resume"}),
            0)
      << read_text(log());
  EXPECT_EQ(run_summary(run).at("generations"), 4);
}

TEST_F(StoreCli, ResumeOfABadStoreExitsWith2AndLeavesItAlone) {
  const fs::path run = dir_ / "run";
  ASSERT_EQ(evocpg({"run", f1(), "qea.generations=2", "--out", run.string()}), 0);
  const fs::path file = store::store_file(run);
  fs::resize_file(file, fs::file_size(file) - 5000);
  const std::string truncated = read_text(file);
  for (const std::string command : {"resume", "show", "export"}) {
    std::vector<std::string> arguments{command, run.string()};
    if (command == "export") arguments.insert(arguments.end(), {"--csv", (dir_ / "csv").string()});
    EXPECT_EQ(evocpg(arguments), 2) << command;
    EXPECT_THAT(read_text(log()), HasSubstr("damaged run store")) << command;
    EXPECT_EQ(read_text(file), truncated) << command;
  }
  EXPECT_EQ(evocpg({"resume", (dir_ / "nothing").string()}), 2);
  EXPECT_THAT(read_text(log()), HasSubstr("no run here"));
}

TEST_F(StoreCli, ExportWritesGenerationsAndEvaluations) {
  const fs::path run = dir_ / "run";
  ASSERT_EQ(evocpg({"run", f1(), "qea.generations=2", "--out", run.string()}), 0);
  ASSERT_EQ(evocpg({"export", run.string(), "--csv", (dir_ / "csv").string()}), 0)
      << read_text(log());
  std::ifstream generations(dir_ / "csv" / "generations.csv");
  std::string line;
  std::getline(generations, line);
  EXPECT_EQ(line,
            "generation,best_fitness,mean_fitness,evaluations,wall_time_s,best.cpg.w1,"
            "best.cpg.w2");
  int rows = 0;
  while (std::getline(generations, line)) ++rows;
  EXPECT_EQ(rows, 3);

  std::ifstream evaluations(dir_ / "csv" / "evaluations.csv");
  std::getline(evaluations, line);
  EXPECT_EQ(line.rfind("generation,candidate,cpg.w1,cpg.w2,bits,fitness,status,reason,worker,"
                       "wall_time_s,",
                       0),
            0u)
      << line;
  EXPECT_THAT(line, HasSubstr(",period"));
  rows = 0;
  while (std::getline(evaluations, line)) ++rows;
  EXPECT_EQ(rows, 3 * 20);
}

}  // namespace
}  // namespace evocpg::testing

// `evocpg sweep`: one run per expanded config, named by its hash; a killed sweep started
// again redoes nothing that was finished and ends as an uninterrupted one.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/config/config.hpp"
#include "core/config/sweep_expansion.hpp"
#include "core/store/run_reader.hpp"
#include "run/evocpg_schema.hpp"
#include "tests/core/store/command.hpp"
#include "tests/core/store/run_history.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const char* sweep_yaml = R"(objective: f1
qea:
  generations: 12
evaluator:
  jobs: 2
parameters:
  cpg.w1: {min: 0.0, max: 8.0, bits: 12}
  cpg.w2: {min: -8.0, max: 0.0, bits: 12}
sweep:
  grid:
    gait.uz: [0.0, 0.4]
  zip:
    seed: [1, 2]
    cpg.tau: [1.0, 1.5]
)";

class SweepCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("evocpg-sweep-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    config_ = dir_ / "sweep.yaml";
    std::ofstream(config_) << sweep_yaml;
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  std::vector<std::string> run_names() const {
    std::vector<std::string> names;
    for (const auto& point :
         config::expand_sweep(config::Config::load(config_, {}, evocpg::evocpg_schema()))) {
      names.push_back(point.config.hash());
    }
    return names;
  }

  fs::path dir_;
  fs::path config_;
};

TEST_F(SweepCli, RunsEveryPointAndSummarisesThem) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run_evocpg({"sweep", config_.string(), "--out", out.string()}, dir_ / "log"), 0)
      << read_text(dir_ / "log");
  const std::string log = read_text(dir_ / "log");
  EXPECT_THAT(log, HasSubstr("run               gait.uz  seed  cpg.tau  status"));
  const auto names = run_names();
  ASSERT_EQ(names.size(), 4u);
  std::ifstream csv(out / "summary.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "run,gait.uz,seed,cpg.tau,status,generations,evaluations,best_fitness");
  std::getline(csv, line);
  EXPECT_EQ(line.rfind(names[0] + ",0.0,1,1.0,finished,13,260,", 0), 0u) << line;
  for (const auto& name : names) {
    const store::RunReader reader(out / name);
    EXPECT_EQ(reader.summary().status, "finished") << name;
    EXPECT_EQ(reader.run().config_hash, name);
  }
  // Started again, it has nothing left to do.
  ASSERT_EQ(run_evocpg({"sweep", config_.string(), "--out", out.string()}, dir_ / "again"), 0);
  EXPECT_THAT(read_text(dir_ / "again"), ::testing::Not(HasSubstr("evocpg run:")));
}

TEST_F(SweepCli, AKilledSweepContinuesWithoutRedoingFinishedRuns) {
  const fs::path reference = dir_ / "reference";
  ASSERT_EQ(run_evocpg({"sweep", config_.string(), "--out", reference.string()}, dir_ / "ref"), 0);
  const fs::path out = dir_ / "out";
  const auto names = run_names();
  {
    Command sweep({"sweep", config_.string(), "--out", out.string()}, dir_ / "killed");
    // Killed once the first run is finished and the second one is under way.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    auto runs_started = [&] {
      const std::string log = read_text(dir_ / "killed");
      int count = 0;
      for (auto at = log.find("evocpg run:"); at != std::string::npos;
           at = log.find("evocpg run:", at + 1)) {
        ++count;
      }
      return count;
    };
    while (std::chrono::steady_clock::now() < deadline && runs_started() < 2) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    sweep.kill_hard();
  }
  const nlohmann::json first_run_history = run_history(out / names[0]);
  const auto first_generations = store::RunReader(out / names[0]).history();
  ASSERT_EQ(store::RunReader(out / names[0]).summary().status, "finished");

  ASSERT_EQ(run_evocpg({"sweep", config_.string(), "--out", out.string()}, dir_ / "continued"), 0)
      << read_text(dir_ / "continued");
  // The finished run was not computed again: its wall times are those of the first attempt.
  const auto after = store::RunReader(out / names[0]).history();
  ASSERT_EQ(after.size(), first_generations.size());
  for (std::size_t g = 0; g < after.size(); ++g) {
    EXPECT_EQ(after[g].wall_time_s, first_generations[g].wall_time_s);
  }
  EXPECT_EQ(read_text(dir_ / "continued").find("-> " + (out / names[0]).string()),
            std::string::npos);
  for (const auto& name : names) {
    EXPECT_EQ(run_history(out / name), run_history(reference / name)) << name;
  }
  EXPECT_EQ(run_history(out / names[0]), first_run_history);
}

// How many runs had begun before the first one ended, in the order the log shows them.
int runs_begun_before_first_end(const std::string& log) {
  const auto first_end = log.find(": finished after");
  int begun = 0;
  for (auto at = log.find("evocpg run:"); at != std::string::npos && at < first_end;
       at = log.find("evocpg run:", at + 1)) {
    ++begun;
  }
  return begun;
}

TEST_F(SweepCli, ConcurrentPointsEqualThePointsRunOneAfterAnother) {
  const fs::path alone = dir_ / "alone";
  ASSERT_EQ(run_evocpg({"sweep", config_.string(), "--out", alone.string(), "--concurrent", "1"},
                       dir_ / "alone.log"),
            0)
      << read_text(dir_ / "alone.log");
  EXPECT_EQ(runs_begun_before_first_end(read_text(dir_ / "alone.log")), 1);
  const fs::path together = dir_ / "together";
  ASSERT_EQ(run_evocpg({"sweep", config_.string(), "--out", together.string(), "--concurrent", "4",
                        "--jobs", "2"},
                       dir_ / "together.log"),
            0)
      << read_text(dir_ / "together.log");
  // The four points did run at once, on the two shared threads.
  const std::string log = read_text(dir_ / "together.log");
  EXPECT_EQ(runs_begun_before_first_end(log), 4) << log;
  EXPECT_THAT(log, HasSubstr("local (2 threads)"));
  for (const auto& name : run_names()) {
    EXPECT_EQ(run_history(together / name), run_history(alone / name)) << name;
  }
  EXPECT_EQ(read_text(together / "summary.csv"), read_text(alone / "summary.csv"));
}

TEST_F(SweepCli, AKilledConcurrentSweepContinuesToTheSameSummary) {
  const fs::path reference = dir_ / "reference";
  ASSERT_EQ(run_evocpg({"sweep", config_.string(), "--out", reference.string()}, dir_ / "ref"), 0);
  const fs::path out = dir_ / "out";
  const auto names = run_names();
  {
    Command sweep({"sweep", config_.string(), "--out", out.string(), "--concurrent", "4"},
                  dir_ / "killed");
    // Killed while every point is under way: each has committed a generation and none has
    // finished (the first to finish would rewrite summary.csv, and none has yet).
    ASSERT_TRUE(eventually(
        [&] {
          for (const auto& name : names) {
            if (committed_generations(out / name) < 1) return false;
          }
          return true;
        },
        std::chrono::seconds(60)));
    sweep.kill_hard();
  }
  int interrupted = 0;
  for (const auto& name : names) {
    const int generations = committed_generations(out / name);
    if (generations > 0 && generations < 13) ++interrupted;
  }
  EXPECT_GE(interrupted, 1) << "the kill came after every point had finished";

  ASSERT_EQ(run_evocpg({"sweep", config_.string(), "--out", out.string(), "--concurrent", "4"},
                       dir_ / "continued"),
            0)
      << read_text(dir_ / "continued");
  for (const auto& name : names) {
    EXPECT_EQ(run_history(out / name), run_history(reference / name)) << name;
  }
  EXPECT_EQ(read_text(out / "summary.csv"), read_text(reference / "summary.csv"));
}

// Hydra's grammar: key=a,b,c on the command line is a grid axis, after the file's.
TEST_F(SweepCli, ACommandLineSweepEqualsTheSameGridInYaml) {
  const char* base = R"(objective: f1
qea:
  generations: 1
evaluator:
  jobs: 2
parameters:
  cpg.w1: {min: 0.0, max: 8.0, bits: 12}
)";
  const fs::path in_yaml = dir_ / "in_yaml.yaml";
  std::ofstream(in_yaml) << base << "sweep:\n  grid:\n    gait.uz: [0.0, 0.4]\n"
                         << "    cpg.tau: [1.0, 1.5]\n    seed: [1, 2]\n";
  const fs::path plain = dir_ / "plain.yaml";
  std::ofstream(plain) << base;
  const fs::path partly = dir_ / "partly.yaml";
  std::ofstream(partly) << base << "sweep:\n  grid:\n    gait.uz: [0.0, 0.4]\n";

  ASSERT_EQ(run_evocpg({"sweep", in_yaml.string(), "--out", (dir_ / "yaml").string()}, dir_ / "l1"),
            0)
      << read_text(dir_ / "l1");
  ASSERT_EQ(run_evocpg({"sweep", plain.string(), "gait.uz=0.0,0.4", "cpg.tau=1.0,1.5", "seed=1,2",
                        "--out", (dir_ / "command_line").string()},
                       dir_ / "l2"),
            0)
      << read_text(dir_ / "l2");
  ASSERT_EQ(run_evocpg({"sweep", partly.string(), "cpg.tau=1.0,1.5", "seed=1,2", "--out",
                        (dir_ / "both").string()},
                       dir_ / "l3"),
            0)
      << read_text(dir_ / "l3");
  const std::string summary = read_text(dir_ / "yaml" / "summary.csv");
  EXPECT_THAT(summary, HasSubstr(",0.4,1.5,2,finished,"));
  EXPECT_EQ(read_text(dir_ / "command_line" / "summary.csv"), summary);
  EXPECT_EQ(read_text(dir_ / "both" / "summary.csv"), summary);

  // A key swept in the file and on the command line is refused.
  EXPECT_EQ(
      run_evocpg({"sweep", partly.string(), "gait.uz=0.2,0.6", "--out", (dir_ / "twice").string()},
                 dir_ / "l4"),
      2);
  EXPECT_THAT(read_text(dir_ / "l4"), HasSubstr("swept twice"));
}

TEST_F(SweepCli, RefusesAConfigWithoutSweepOrParameters) {
  const fs::path plain = dir_ / "plain.yaml";
  std::ofstream(plain) << "objective: f1\nparameters:\n  cpg.w1: {min: 0, max: 8}\n";
  EXPECT_EQ(run_evocpg({"sweep", plain.string(), "--out", (dir_ / "o").string()}, dir_ / "l1"), 2);
  EXPECT_THAT(read_text(dir_ / "l1"), HasSubstr("has no sweep: section"));
  const fs::path walk = dir_ / "walk.yaml";
  std::ofstream(walk) << "objective: f2\nsweep:\n  grid:\n    gait.uz: [0, 0.4]\n";
  EXPECT_EQ(run_evocpg({"sweep", walk.string(), "--out", (dir_ / "o").string()}, dir_ / "l2"), 2);
  EXPECT_THAT(read_text(dir_ / "l2"), HasSubstr("no parameters section"));
  EXPECT_EQ(run_evocpg({"run", config_.string(), "--out", (dir_ / "r").string()}, dir_ / "l3"), 2);
  EXPECT_THAT(read_text(dir_ / "l3"), HasSubstr("evocpg sweep"));
}

}  // namespace
}  // namespace evocpg::testing

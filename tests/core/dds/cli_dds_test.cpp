// `evocpg run CONFIG evaluator.kind=dds` as a user runs it, against the same run with the
// local evaluator.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "core/store/run_reader.hpp"
#include "tests/core/dds/dds_test_support.hpp"
#include "tests/core/store/run_history.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;

TEST(DdsRun, GivesTheLocalRunsResultBitForBit) {
  const int domain = use_loopback_domain();
  const fs::path dir = fs::temp_directory_path() / "evocpg-dds-cli";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string config = std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/f1.yaml";
  const std::string loopback = std::string(EVOCPG_SOURCE_DIR) + "/configs/dds/loopback.xml";
  auto run = [&](const std::string& name, const std::vector<std::string>& overrides) {
    std::vector<std::string> arguments{"run", config, "qea.generations=6"};
    arguments.insert(arguments.end(), overrides.begin(), overrides.end());
    arguments.insert(arguments.end(), {"--out", (dir / name).string()});
    ChildProcess process(evocpg_executable(), arguments, dir / (name + ".log"));
    const int status = process.wait();
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << name << ":\n"
                                                               << read_text(dir / (name + ".log"));
  };
  run("local", {});
  run("dds", {"evaluator.kind=dds", "evaluator.spawn=2", "evaluator.min_workers=2",
              "evaluator.domain=" + std::to_string(domain), "evaluator.dds_config=" + loopback});
  const nlohmann::json local = run_history(dir / "local");
  ASSERT_EQ(local.size(), 7u);
  EXPECT_EQ(run_history(dir / "dds"), local);
  EXPECT_EQ(store::RunReader(dir / "dds").run().config_hash,
            store::RunReader(dir / "local").run().config_hash);
  const std::string log = read_text(dir / "dds.log");
  EXPECT_NE(log.find("workers 2"), std::string::npos) << log;
  EXPECT_NE(log.find(": stopped"), std::string::npos) << "spawned workers were not stopped cleanly";
  fs::remove_all(dir);
}

// `evocpg sweep --concurrent` over DDS: the points run at once on one pool of workers, and
// each point's run is the local sweep's, bit for bit.
// Scenario walks handed out one a task to DDS workers and combined in the master give the
// run whose candidates walked their scenarios one after another in one place.
TEST(DdsRun, ScenarioWalksAsTasksGiveTheRunOfWholeCandidates) {
  const int domain = use_loopback_domain();
  const fs::path dir = fs::temp_directory_path() / "evocpg-dds-scenarios";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string config = std::string(EVOCPG_SOURCE_DIR) + "/configs/robust/smoke.yaml";
  const std::string loopback = std::string(EVOCPG_SOURCE_DIR) + "/configs/dds/loopback.xml";
  auto run = [&](const std::string& name, const std::vector<std::string>& overrides) {
    std::vector<std::string> arguments{"run", config};
    arguments.insert(arguments.end(), overrides.begin(), overrides.end());
    arguments.insert(arguments.end(), {"--out", (dir / name).string()});
    ChildProcess process(evocpg_executable(), arguments, dir / (name + ".log"));
    const int status = process.wait();
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << name << ":\n"
                                                               << read_text(dir / (name + ".log"));
  };
  run("whole", {"evaluator.split_parts=false", "--jobs", "1"});
  run("dds", {"evaluator.kind=dds", "evaluator.spawn=2", "evaluator.min_workers=2",
              "evaluator.domain=" + std::to_string(domain), "evaluator.dds_config=" + loopback});
  const nlohmann::json whole = run_history(dir / "whole");
  ASSERT_EQ(whole.size(), 3u);
  EXPECT_EQ(run_history(dir / "dds"), whole);
  EXPECT_NE(read_text(dir / "dds.log").find("3 tasks a candidate"), std::string::npos);
  fs::remove_all(dir);
}

TEST(DdsSweep, ConcurrentPointsEqualTheLocalSweepBitForBit) {
  const int domain = use_loopback_domain();
  const fs::path dir = fs::temp_directory_path() / "evocpg-dds-sweep";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path config = dir / "sweep.yaml";
  std::ofstream(config) << "objective: f1\nqea:\n  generations: 6\nparameters:\n"
                           "  cpg.w1: {min: 0.0, max: 8.0, bits: 12}\n"
                           "  cpg.w2: {min: -8.0, max: 0.0, bits: 12}\n"
                           "sweep:\n  grid:\n    seed: [1, 2, 3]\n";
  const std::string loopback = std::string(EVOCPG_SOURCE_DIR) + "/configs/dds/loopback.xml";
  auto sweep = [&](const std::string& name, const std::vector<std::string>& options) {
    std::vector<std::string> arguments{"sweep", config.string(), "--out", (dir / name).string()};
    arguments.insert(arguments.end(), options.begin(), options.end());
    ChildProcess process(evocpg_executable(), arguments, dir / (name + ".log"));
    const int status = process.wait();
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << name << ":\n"
                                                               << read_text(dir / (name + ".log"));
  };
  sweep("local", {"--concurrent", "1"});
  sweep("dds",
        {"--concurrent", "3", "evaluator.kind=dds", "evaluator.spawn=2", "evaluator.min_workers=2",
         "evaluator.domain=" + std::to_string(domain), "evaluator.dds_config=" + loopback});
  const std::string log = read_text(dir / "dds.log");
  // All three had begun before the first ended.
  const auto first_end = log.find(": finished after");
  ASSERT_NE(first_end, std::string::npos) << log;
  int begun = 0;
  for (auto at = log.find("evocpg run:"); at != std::string::npos && at < first_end;
       at = log.find("evocpg run:", at + 1)) {
    ++begun;
  }
  EXPECT_EQ(begun, 3) << log;
  int points = 0;
  for (const auto& entry : fs::directory_iterator(dir / "local")) {
    // A point's directory, not the link that names it by its swept values.
    if (entry.is_symlink() || !entry.is_directory()) continue;
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(run_history(dir / "dds" / name), run_history(entry.path())) << name;
    ++points;
  }
  EXPECT_EQ(points, 3);
  EXPECT_EQ(read_text(dir / "dds" / "summary.csv"), read_text(dir / "local" / "summary.csv"));
  fs::remove_all(dir);
}

// Two `evocpg run` masters on one domain share its workers: while both run, both progress,
// and neither waits for the other to end.
TEST(DdsRun, TwoMastersShareOnePoolFairly) {
  const int domain = use_loopback_domain();
  const fs::path dir = fs::temp_directory_path() / "evocpg-dds-two-masters";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string config = std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/f1.yaml";
  constexpr int kGenerations = 61;
  auto master = [&](const std::string& name, int seed) {
    return ChildProcess(
        evocpg_executable(),
        {"run", config, "qea.generations=" + std::to_string(kGenerations - 1),
         "seed=" + std::to_string(seed), "evaluator.kind=dds", "evaluator.min_workers=2",
         "evaluator.domain=" + std::to_string(domain), "--out", (dir / name).string()},
        dir / (name + ".log"));
  };
  // Both masters wait for the workers, so neither has a head start.
  ChildProcess first = master("a", 1);
  ChildProcess second = master("b", 2);
  ASSERT_TRUE(wait_for_text(dir / "a.log", "announced", std::chrono::seconds(30)));
  ASSERT_TRUE(wait_for_text(dir / "b.log", "announced", std::chrono::seconds(30)));
  std::vector<ChildProcess> workers;
  for (int i = 0; i < 2; ++i) workers.push_back(start_worker(domain, dir / "workers.log"));
  for (ChildProcess* run : {&first, &second}) {
    const int status = run->wait();
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
        << read_text(dir / "a.log") << read_text(dir / "b.log");
  }

  // When each generation ended, counted from the start of the run's first generation (which
  // includes the wait for the workers, the same for both): the store records how long each
  // took.
  std::map<std::string, std::vector<double>> ends;
  for (const char* run : {"a", "b"}) {
    const store::RunReader reader(dir / run);
    std::set<std::string> names;
    double elapsed = 0.0;
    for (const auto& generation : reader.history()) {
      elapsed += generation.wall_time_s;
      ends[run].push_back(elapsed);
      for (const auto& evaluation : generation.evaluations) names.insert(evaluation.result.worker);
    }
    ASSERT_EQ(ends[run].size(), static_cast<std::size_t>(kGenerations)) << run;
    EXPECT_EQ(names.size(), 2u) << run << " was not computed by both workers";
  }
  // When the first run ended, the other had done at least half of its generations.
  const double first_end = std::min(ends["a"].back(), ends["b"].back());
  const std::vector<double>& other = ends["a"].back() <= ends["b"].back() ? ends["b"] : ends["a"];
  const auto done = std::upper_bound(other.begin(), other.end(), first_end) - other.begin();
  EXPECT_GE(done, kGenerations / 2)
      << "one master had most of the pool: the other had done " << done << " of " << kGenerations
      << " generations when the first ended, at " << first_end << " s";
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

// `evocpg experiment --dds`, its seeds at once: the same numbers as the local experiment.
TEST(DdsExperiment, Table1EqualsTheLocalOne) {
  const int domain = use_loopback_domain();
  const fs::path dir = fs::temp_directory_path() / "evocpg-dds-experiment";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string loopback = std::string(EVOCPG_SOURCE_DIR) + "/configs/dds/loopback.xml";
  auto experiment = [&](const std::string& name, const std::vector<std::string>& options) {
    std::vector<std::string> arguments{"experiment", "table1", "--seeds",
                                       "2",          "--out",  (dir / name).string()};
    arguments.insert(arguments.end(), options.begin(), options.end());
    ChildProcess process(evocpg_executable(), arguments, dir / (name + ".log"));
    const int status = process.wait();
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << name << ":\n"
                                                               << read_text(dir / (name + ".log"));
  };
  // The local seeds one after another, those over DDS at once.
  experiment("local", {"--concurrent", "1"});
  experiment("dds", {"--dds", "--workers", "2", "--concurrent", "2", "--evaluator",
                     "evaluator.domain=" + std::to_string(domain), "--evaluator",
                     "evaluator.dds_config=" + loopback});
  const nlohmann::json local = nlohmann::json::parse(read_text(dir / "local" / "summary.json"));
  EXPECT_EQ(nlohmann::json::parse(read_text(dir / "dds" / "summary.json")), local);
  for (const char* seed : {"seed-1", "seed-2"}) {
    EXPECT_EQ(run_history(dir / "dds" / "table1" / "runs" / seed),
              run_history(dir / "local" / "table1" / "runs" / seed))
        << seed;
  }
  const std::string log = read_text(dir / "dds.log");
  EXPECT_LT(log.rfind("evocpg run:"), log.find(": finished after")) << "the seeds did not overlap";
  EXPECT_NE(read_text(dir / "dds.log").find("workers 2"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace evocpg::testing

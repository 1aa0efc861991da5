// A run SIGKILLed at random moments and resumed each time gives the uninterrupted run's
// history and result bit for bit (README, Run directory and resuming).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <thread>

#include "core/store/store_schema.hpp"
#include "optimizers/pagmo_algorithms.hpp"
#include "tests/core/store/command.hpp"
#include "tests/core/store/run_history.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;

class KillAndResume : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = fresh_test_directory("evocpg-kill"); }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  // Runs `config overrides` into `name` uninterrupted, then again into `name`-killed, killing
  // the master at least `kills` times at random moments and resuming it each time, until at
  // least one kill has landed amid the run (a run that ends first starts over); compares the
  // two.
  void compare_with_killed_run(const std::string& config, const std::vector<std::string>& overrides,
                               int kills) {
    const fs::path reference = dir_ / "reference";
    const fs::path killed = dir_ / "killed";
    std::vector<std::string> run{"run", config};
    run.insert(run.end(), overrides.begin(), overrides.end());
    std::vector<std::string> first = run;
    first.insert(first.end(), {"--out", reference.string()});
    const auto reference_start = std::chrono::steady_clock::now();
    ASSERT_EQ(run_evocpg(first, dir_ / "reference.log"), 0) << read_text(dir_ / "reference.log");
    const auto reference_time = std::chrono::duration_cast<std::chrono::milliseconds>(
        std::chrono::steady_clock::now() - reference_start);
    // Any moment of the uninterrupted run's own time, start-up included: a kill then lands
    // amid the run often enough on a fast machine and on a loaded one alike.
    const std::chrono::milliseconds window = reference_time;
    std::random_device device;
    const unsigned seed = device();
    std::mt19937 random(seed);
    std::uniform_int_distribution<long> moment(0, window.count());
    run.insert(run.end(), {"--out", killed.string(), "--resume"});
    int killed_midway = 0;  // kills that left some but not all generations committed
    const int total = static_cast<int>(run_history(reference).size());
    // On a loaded machine a kill may land before the first commit or after the last; a few
    // more then, so that at least one lands amid the run.
    for (int attempt = 0; attempt < kills || (killed_midway == 0 && attempt < 5 * kills);
         ++attempt) {
      // The first start (and any before the store exists) is `run --resume`; later ones
      // are `resume DIR`, as a user would continue.
      const std::vector<std::string> arguments =
          store::holds_run(killed) ? std::vector<std::string>{"resume", killed.string()} : run;
      Command command(arguments, dir_ / "killed.log");
      std::this_thread::sleep_for(std::chrono::milliseconds(moment(random)));
      command.kill_hard();
      if (store::holds_run(killed)) {
        const int committed = run_summary(killed).at("generations").get<int>();
        killed_midway += committed > 0 && committed < total ? 1 : 0;
        // Finished before any kill landed amid it: once more from the start.
        if (committed == total && killed_midway == 0) fs::remove_all(killed);
      }
    }
    const std::vector<std::string> last =
        store::holds_run(killed) ? std::vector<std::string>{"resume", killed.string()} : run;
    ASSERT_EQ(run_evocpg(last, dir_ / "killed.log"), 0) << "random seed " << seed << "\n"
                                                        << read_text(dir_ / "killed.log");

    const nlohmann::json expected = run_history(reference);
    const nlohmann::json actual = run_history(killed);
    ASSERT_EQ(actual.size(), expected.size()) << "random seed " << seed;
    for (std::size_t g = 0; g < expected.size(); ++g) {
      EXPECT_EQ(actual[g], expected[g]) << "generation " << g << ", random seed " << seed;
    }
    EXPECT_EQ(run_summary(killed), run_summary(reference));
    // Otherwise the test would not have resumed anything.
    EXPECT_GE(killed_midway, 1) << "random seed " << seed;
  }

  fs::path dir_;
};

TEST_F(KillAndResume, LocalEvaluatorGivesTheUninterruptedRunBitForBit) {
  compare_with_killed_run(std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/f1.yaml",
                          {"qea.generations=120", "seed=11", "evaluator.jobs=2"}, 5);
}

TEST_F(KillAndResume, DdsEvaluatorWithSpawnedWorkersGivesTheUninterruptedRunBitForBit) {
  const int domain = use_loopback_domain();
  const std::string loopback = std::string(EVOCPG_SOURCE_DIR) + "/configs/dds/loopback.xml";
  compare_with_killed_run(
      std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/f1.yaml",
      {"qea.generations=100", "seed=5", "evaluator.kind=dds", "evaluator.spawn=2",
       "evaluator.min_workers=2", "evaluator.domain=" + std::to_string(domain),
       "evaluator.dds_config=" + loopback},
      4);
}

// Scenario walks, each a task, redrawn every generation: the same scenarios after a resume.
TEST_F(KillAndResume, ScenarioWalksGiveTheUninterruptedRunBitForBit) {
  compare_with_killed_run(std::string(EVOCPG_SOURCE_DIR) + "/configs/robust/smoke.yaml",
                          {"qea.generations=12", "walk.duration=1", "evaluator.jobs=2"}, 4);
}

// Every pagmo algorithm offered: one history on one thread, on two, over two DDS workers,
// and killed and resumed several times.
class PagmoKillAndResume : public KillAndResume,
                           public ::testing::WithParamInterface<std::string> {};

TEST_P(PagmoKillAndResume, OneHistoryOnOneAndTwoThreadsOverDdsAndAfterKills) {
  const PagmoAlgorithm& algorithm = *find_pagmo_algorithm(GetParam());
  // A generation of ten at a time, or one point at a time: about 400 generations either way,
  // long enough for kills to land amid the run (sga's generations often repeat a point,
  // which is asked once).
  const int evaluations = algorithm.name == "sga" ? 2000 : algorithm.generational ? 4000 : 400;
  const std::string config = std::string(EVOCPG_SOURCE_DIR) + "/configs/benchmarks/dejong_f1.yaml";
  const std::vector<std::string> run = {
      "optimizer.kind=pagmo", "pagmo.algorithm=" + algorithm.name, "pagmo.population=10",
      "pagmo.gaco.ker=5", "optimizer.evaluations=" + std::to_string(evaluations), "seed=7",
      // cmaes and xnes would stop early at De Jong F1's minimum.
      "pagmo.cmaes.ftol=0", "pagmo.cmaes.xtol=0", "pagmo.xnes.ftol=0", "pagmo.xnes.xtol=0"};
  std::vector<std::string> two_threads = run;
  two_threads.push_back("evaluator.jobs=2");
  compare_with_killed_run(config, two_threads, 4);
  const nlohmann::json expected = run_history(dir_ / "reference");

  std::vector<std::string> one_thread = {"run", config};
  one_thread.insert(one_thread.end(), run.begin(), run.end());
  one_thread.insert(one_thread.end(), {"evaluator.jobs=1", "--out", (dir_ / "serial").string()});
  ASSERT_EQ(run_evocpg(one_thread, dir_ / "serial.log"), 0) << read_text(dir_ / "serial.log");
  EXPECT_EQ(run_history(dir_ / "serial"), expected);

  const std::string loopback = std::string(EVOCPG_SOURCE_DIR) + "/configs/dds/loopback.xml";
  std::vector<std::string> dds = {"run", config};
  dds.insert(dds.end(), run.begin(), run.end());
  dds.insert(dds.end(), {"evaluator.kind=dds", "evaluator.spawn=2", "evaluator.min_workers=2",
                         "evaluator.domain=" + std::to_string(use_loopback_domain()),
                         "evaluator.dds_config=" + loopback, "--out", (dir_ / "dds").string()});
  ASSERT_EQ(run_evocpg(dds, dir_ / "dds.log"), 0) << read_text(dir_ / "dds.log");
  EXPECT_EQ(run_history(dir_ / "dds"), expected);
}

std::vector<std::string> pagmo_algorithm_names() {
  std::vector<std::string> names;
  for (const PagmoAlgorithm& algorithm : pagmo_algorithms()) names.push_back(algorithm.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Pagmo, PagmoKillAndResume, ::testing::ValuesIn(pagmo_algorithm_names()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace evocpg::testing

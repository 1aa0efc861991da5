// One writer per run directory: a second `run`, `resume` or `sweep` on a directory another
// process writes to exits 2 at once, naming that process, and the first one is not disturbed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>

#include "core/store/run_lock.hpp"
#include "tests/core/store/command.hpp"
#include "tests/core/store/run_history.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string f1_config = std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/f1.yaml";

std::string this_host() {
  char name[256] = {};
  gethostname(name, sizeof name - 1);
  return name;
}

// True once `directory`'s lock file names `pid`: that process holds the directory.
bool held_by(const fs::path& directory, pid_t pid) {
  return read_text(store::RunLock::file(directory)).rfind(std::to_string(pid) + " ", 0) == 0;
}

std::string being_written_by(const fs::path& directory, pid_t pid) {
  return directory.string() + " is being written by pid " + std::to_string(pid) + " on " +
         this_host();
}

class RunLockCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = fresh_test_directory("evocpg-lock-cli"); }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  // A run long enough (several seconds) that a second process started beside it finds it
  // going on.
  std::vector<std::string> long_run(const fs::path& out) const {
    return {"run",   f1_config,   "qea.generations=80", "seed=3", "evaluator.jobs=1",
            "--out", out.string()};
  }

  fs::path dir_;
};

TEST_F(RunLockCli, OfTwoRunsStartedTogetherOneProceedsAndTheOtherExits2) {
  const fs::path out = dir_ / "out";
  Command a(long_run(out), dir_ / "a.log");
  Command b(long_run(out), dir_ / "b.log");
  const int status_a = a.wait();
  const int status_b = b.wait();
  const bool a_won = status_a == 0;
  ASSERT_EQ(a_won ? status_b : status_a, 2)
      << read_text(dir_ / "a.log") << read_text(dir_ / "b.log");
  ASSERT_EQ(a_won ? status_a : status_b, 0)
      << read_text(dir_ / "a.log") << read_text(dir_ / "b.log");
  const std::string loser_log = read_text(dir_ / (a_won ? "b.log" : "a.log"));
  EXPECT_THAT(loser_log, HasSubstr(being_written_by(out, a_won ? a.pid() : b.pid())));

  const nlohmann::json summary = run_summary(out);
  EXPECT_EQ(summary.at("status"), "finished");
  EXPECT_EQ(summary.at("generations"), 81);
  const fs::path reference = dir_ / "reference";
  ASSERT_EQ(run_evocpg(long_run(reference), dir_ / "reference.log"), 0);
  EXPECT_EQ(run_history(out), run_history(reference));
}

TEST_F(RunLockCli, ResumingARunThatIsGoingOnIsRefused) {
  const fs::path out = dir_ / "out";
  Command running(long_run(out), dir_ / "running.log");
  ASSERT_TRUE(eventually([&] { return committed_generations(out) > 0; }, std::chrono::seconds(60)))
      << read_text(dir_ / "running.log");

  EXPECT_EQ(run_evocpg({"resume", out.string()}, dir_ / "resume.log"), 2);
  EXPECT_THAT(read_text(dir_ / "resume.log"), HasSubstr(being_written_by(out, running.pid())));
  std::vector<std::string> run_resume = long_run(out);
  run_resume.push_back("--resume");
  EXPECT_EQ(run_evocpg(run_resume, dir_ / "run-resume.log"), 2);
  EXPECT_THAT(read_text(dir_ / "run-resume.log"), HasSubstr(being_written_by(out, running.pid())));
  // Refused while the run was still going: it had not finished then.
  EXPECT_LT(committed_generations(out), 81);

  ASSERT_EQ(running.wait(), 0) << read_text(dir_ / "running.log");
  EXPECT_EQ(run_summary(out).at("status"), "finished");
  EXPECT_EQ(run_summary(out).at("generations"), 81);
}

TEST_F(RunLockCli, ARunKilledWithSigkillLeavesNoLockAndResumesAtOnce) {
  const fs::path out = dir_ / "out";
  Command killed(long_run(out), dir_ / "killed.log");
  ASSERT_TRUE(eventually([&] { return committed_generations(out) > 0; }, std::chrono::seconds(60)))
      << read_text(dir_ / "killed.log");
  ASSERT_TRUE(held_by(out, killed.pid()));
  killed.kill_hard();
  ASSERT_LT(committed_generations(out), 81);

  ASSERT_EQ(run_evocpg({"resume", out.string()}, dir_ / "resume.log"), 0)
      << read_text(dir_ / "resume.log");
  const fs::path reference = dir_ / "reference";
  ASSERT_EQ(run_evocpg(long_run(reference), dir_ / "reference.log"), 0);
  EXPECT_EQ(run_history(out), run_history(reference));
  EXPECT_EQ(run_summary(out), run_summary(reference));
}

TEST_F(RunLockCli, ASecondSweepOnOneDirectoryIsRefused) {
  const fs::path config = dir_ / "sweep.yaml";
  std::ofstream(config) << "objective: f1\nqea:\n  generations: 60\nevaluator:\n  jobs: 1\n"
                           "parameters:\n  cpg.w1: {min: 0.0, max: 8.0, bits: 12}\n"
                           "  cpg.w2: {min: -8.0, max: 0.0, bits: 12}\n"
                           "sweep:\n  grid:\n    seed: [1, 2, 3]\n";
  const fs::path out = dir_ / "out";
  Command first({"sweep", config.string(), "--out", out.string()}, dir_ / "first.log");
  ASSERT_TRUE(eventually([&] { return fs::exists(out) && held_by(out, first.pid()); },
                         std::chrono::seconds(60)))
      << read_text(dir_ / "first.log");

  EXPECT_EQ(run_evocpg({"sweep", config.string(), "--out", out.string()}, dir_ / "second.log"), 2);
  EXPECT_THAT(read_text(dir_ / "second.log"), HasSubstr(being_written_by(out, first.pid())));

  ASSERT_EQ(first.wait(), 0) << read_text(dir_ / "first.log");
  const std::string summary = read_text(out / "summary.csv");
  EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'), 4) << summary;
  EXPECT_EQ(summary.find("pending"), std::string::npos) << summary;
}

}  // namespace
}  // namespace evocpg::testing

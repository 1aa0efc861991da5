// examples/one_plus_lambda_es: a user's optimiser in one file, run by its own evocpg build
// from YAML with the run store, resumed bit for bit after a SIGKILL, and over DDS workers of
// the same build; its keys are validated like every other.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "core/store/store_schema.hpp"
#include "tests/core/store/command.hpp"
#include "tests/core/store/run_history.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class OnePlusLambdaEs : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = fresh_test_directory("evocpg-es"); }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  static fs::path program() {
    return fs::path(EVOCPG_BINARY_DIR) / "examples/one_plus_lambda_es/evocpg-es";
  }
  int es(const std::vector<std::string>& arguments) const {
    return run_evocpg(arguments, dir_ / "log.txt", program());
  }
  std::string log() const { return read_text(dir_ / "log.txt"); }
  static std::string config() {
    return std::string(EVOCPG_SOURCE_DIR) + "/examples/one_plus_lambda_es/es.yaml";
  }

  fs::path dir_;
};

TEST_F(OnePlusLambdaEs, RunsFromYamlLocallyAndOverDdsWorkersToTheSameHistory) {
  const fs::path local = dir_ / "local";
  ASSERT_EQ(es({"run", config(), "--jobs", "2", "--out", local.string()}), 0) << log();
  const nlohmann::json summary = run_summary(local);
  EXPECT_EQ(summary.at("status"), "finished");
  EXPECT_EQ(summary.at("evaluations"), 2000);
  // Rosenbrock's minimum is 0 at (1, 1).
  EXPECT_LT(summary.at("best").at("fitness").get<double>(), 1e-3);

  const fs::path dds = dir_ / "dds";
  ASSERT_EQ(
      es({"run", config(), "evaluator.kind=dds", "evaluator.spawn=2", "evaluator.min_workers=2",
          "evaluator.domain=" + std::to_string(use_loopback_domain()), "--out", dds.string()}),
      0)
      << log();
  EXPECT_THAT(log(), HasSubstr(", dds (domain"));
  EXPECT_EQ(run_history(dds), run_history(local));
}

TEST_F(OnePlusLambdaEs, AKilledRunResumesToTheUninterruptedHistory) {
  const std::vector<std::string> longer = {"optimizer.evaluations=8000"};
  const fs::path reference = dir_ / "reference";
  std::vector<std::string> run = {"run", config(), longer[0]};
  std::vector<std::string> first = run;
  first.insert(first.end(), {"--out", reference.string()});
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(es(first), 0) << log();
  const auto whole = std::chrono::steady_clock::now() - start;
  const int total = run_summary(reference).at("generations").get<int>();

  // Killed a third of the way in (later if that was too early, on a slow machine), then
  // resumed as a user would.
  const fs::path killed = dir_ / "killed";
  run.insert(run.end(), {"--out", killed.string(), "--resume"});
  int committed = 0;
  for (int attempt = 1; attempt <= 6 && (committed == 0 || committed == total); ++attempt) {
    fs::remove_all(killed);
    Command command(run, dir_ / "killed.log", {}, program());
    std::this_thread::sleep_for(whole * attempt / 6);
    command.kill_hard();
    committed = store::holds_run(killed) ? run_summary(killed).at("generations").get<int>() : 0;
  }
  ASSERT_GT(committed, 0);
  ASSERT_LT(committed, total);
  ASSERT_EQ(es({"resume", killed.string()}), 0) << log();
  EXPECT_EQ(run_history(killed), run_history(reference));
}

TEST_F(OnePlusLambdaEs, ItsOwnKeysAreValidatedWithFileLineAndKey) {
  const fs::path bad = dir_ / "bad.yaml";
  std::ofstream(bad)
      << "objective: dejong2\noptimizer:\n  kind: one_plus_lambda\nes:\n  offspring: 0\n";
  EXPECT_EQ(es({"run", bad.string(), "--out", (dir_ / "bad").string()}), 2);
  EXPECT_THAT(log(), HasSubstr(bad.string() + ":5:3: es.offspring: out of range"));
  // A binary problem has no box for it to search.
  EXPECT_EQ(
      es({"config", "check", std::string(EVOCPG_SOURCE_DIR) + "/configs/benchmarks/knapsack.yaml",
          "optimizer.kind=one_plus_lambda"}),
      2);
  EXPECT_THAT(log(), HasSubstr("optimizer.kind=one_plus_lambda needs continuous parameters"));
  // evocpg itself does not know the optimiser.
  EXPECT_EQ(run_evocpg({"config", "check", config()}, dir_ / "log.txt"), 2);
  EXPECT_THAT(log(), HasSubstr("optimizer.kind: \"one_plus_lambda\" is not one of"));
}

}  // namespace
}  // namespace evocpg::testing

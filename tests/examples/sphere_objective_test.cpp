// examples/sphere_objective: a user's objective in one file, run by its own evocpg build
// locally and over DDS workers of the same build, with its config section validated like
// every other.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/core/store/command.hpp"
#include "tests/core/store/run_history.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class SphereObjective : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = fresh_test_directory("evocpg-sphere"); }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  int sphere(const std::vector<std::string>& arguments) const {
    return run_evocpg(arguments, dir_ / "log.txt",
                      fs::path(EVOCPG_BINARY_DIR) / "examples/sphere_objective/evocpg-sphere");
  }
  std::string log() const { return read_text(dir_ / "log.txt"); }

  static std::string config() {
    return std::string(EVOCPG_SOURCE_DIR) + "/examples/sphere_objective/sphere.yaml";
  }

  fs::path dir_;
};

TEST_F(SphereObjective, RunsLocallyAndOverDdsWorkersToTheSameHistory) {
  const fs::path local = dir_ / "local";
  ASSERT_EQ(sphere({"run", config(), "--jobs", "2", "--out", local.string()}), 0) << log();
  const nlohmann::json summary = run_summary(local);
  EXPECT_EQ(summary.at("status"), "finished");
  EXPECT_EQ(summary.at("evaluations"), 10 * 2 * 151);
  // The minimum is 0 at x_i = 1; 16 bits over [-5.12, 5.12] resolve it to 1.6e-4.
  EXPECT_LT(summary.at("best").at("fitness").get<double>(), 0.05);
  EXPECT_NEAR(summary.at("best").at("parameters").at("x3").get<double>(), 1.0, 0.15);

  const fs::path dds = dir_ / "dds";
  ASSERT_EQ(
      sphere({"run", config(), "evaluator.kind=dds", "evaluator.spawn=2", "evaluator.min_workers=2",
              "evaluator.domain=" + std::to_string(use_loopback_domain()), "--out", dds.string()}),
      0)
      << log();
  EXPECT_THAT(log(), HasSubstr("(sphere), config"));
  EXPECT_THAT(log(), HasSubstr(", dds (domain"));
  EXPECT_THAT(log(), HasSubstr("worker"));  // the spawned workers' own lines
  EXPECT_EQ(run_history(dds), run_history(local));
}

TEST_F(SphereObjective, ItsOwnKeysAreValidatedWithFileLineAndKey) {
  const fs::path bad = dir_ / "bad.yaml";
  std::ofstream(bad) << "objective: sphere\nsphere:\n  dimensions: 0\n";
  EXPECT_EQ(sphere({"eval", bad.string()}), 2);
  EXPECT_THAT(log(), HasSubstr(bad.string() + ":3:3: sphere.dimensions: out of range"));
  EXPECT_EQ(sphere({"eval", config(), "sphere.centre=2"}), 2);
  EXPECT_THAT(log(), HasSubstr("sphere.centre: unknown key"));
  // evocpg itself does not know the objective.
  EXPECT_EQ(run_evocpg({"eval", config()}, dir_ / "log.txt"), 2);
  EXPECT_THAT(log(), HasSubstr("objective: \"sphere\" is not one of"));
  // The example's build still runs evocpg's own objectives.
  EXPECT_EQ(sphere({"eval", std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/f1.yaml"}), 0)
      << log();
}

}  // namespace
}  // namespace evocpg::testing

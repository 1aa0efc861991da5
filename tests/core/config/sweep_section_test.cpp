// The `sweep:` section read on its own: its axes as written, and each refusal at its line.
#include "core/config/sweep_section.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "core/config/config_error.hpp"

namespace evocpg::config {
namespace {

using ::testing::HasSubstr;

Sweep parsed(const std::string& yaml) {
  WrittenKeys written;
  return parse_sweep_section(YAML::Load(yaml)["sweep"], "s.yaml", written);
}

ConfigError refusal(const std::string& yaml) {
  try {
    parsed(yaml);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << yaml;
  return ConfigError({}, "", "");
}

TEST(SweepSection, ReadsGridAndZipAxesWithTheirValuesAsWritten) {
  const Sweep sweep = parsed(
      "sweep:\n"
      "  grid:\n"
      "    gait.uz: [0, 0.4]\n"
      "    sim.engine: [bullet, \"mujoco\"]\n"
      "  zip:\n"
      "    seed: [1, 2, 3]\n"
      "    cpg.tau: [1.0, 1.5, 2.0]\n");
  ASSERT_EQ(sweep.grid.size(), 2u);
  EXPECT_EQ(sweep.grid[0].path, "gait.uz");
  EXPECT_EQ(describe(sweep.grid[0].where), "s.yaml:3:5");
  ASSERT_EQ(sweep.grid[0].values.size(), 2u);
  EXPECT_EQ(sweep.grid[0].values[1].yaml, "0.4");
  EXPECT_EQ(describe(sweep.grid[0].values[1].where), "s.yaml:3:18");
  EXPECT_EQ(sweep.grid[1].path, "sim.engine");
  EXPECT_EQ(sweep.grid[1].values[1].text, "mujoco");
  ASSERT_EQ(sweep.zip.size(), 2u);
  EXPECT_EQ(sweep.zip[0].path, "seed");
  EXPECT_EQ(sweep.zip[1].path, "cpg.tau");
  EXPECT_EQ(sweep.zip[1].values[2].text, "2.0");
}

TEST(SweepSection, RefusesZippedListsOfDifferentLengths) {
  const ConfigError e = refusal(
      "sweep:\n"
      "  zip:\n"
      "    seed: [1, 2, 3]\n"
      "    cpg.tau: [1.0, 1.5]\n");
  EXPECT_EQ(describe(e.where()), "s.yaml:4:5");
  EXPECT_EQ(e.key(), "sweep.zip.cpg.tau");
  EXPECT_THAT(e.what(), HasSubstr("zipped lists must have one length: 2 values here, 3 in seed"));
}

TEST(SweepSection, RefusesAKeySweptInGridAndZip) {
  const ConfigError e = refusal(
      "sweep:\n"
      "  grid:\n"
      "    seed: [1, 2]\n"
      "  zip:\n"
      "    seed: [3, 4]\n");
  EXPECT_EQ(describe(e.where()), "s.yaml:5:5");
  EXPECT_EQ(e.key(), "sweep.zip.seed");
  EXPECT_THAT(e.what(), HasSubstr("swept twice, in grid and zip (also at s.yaml:3:5)"));
}

TEST(SweepSection, RefusesAKindOtherThanGridOrZip) {
  const ConfigError e = refusal(
      "sweep:\n"
      "  grdi:\n"
      "    seed: [1, 2]\n");
  EXPECT_EQ(describe(e.where()), "s.yaml:2:3");
  EXPECT_EQ(e.key(), "sweep.grdi");
  EXPECT_THAT(e.what(), HasSubstr("unknown key (expected grid or zip)"));
}

TEST(SweepSection, RefusesAnAxisThatIsNotANonEmptyList) {
  const ConfigError e = refusal(
      "sweep:\n"
      "  grid:\n"
      "    seed: []\n");
  EXPECT_EQ(describe(e.where()), "s.yaml:3:5");
  EXPECT_EQ(e.key(), "sweep.grid.seed");
  EXPECT_THAT(e.what(), HasSubstr("expected a non-empty list of values"));
}

TEST(SweepSection, RefusesAValueThatIsAList) {
  const ConfigError e = refusal(
      "sweep:\n"
      "  grid:\n"
      "    seed: [1, [2, 3]]\n");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.key(), "sweep.grid.seed");
  EXPECT_THAT(e.what(), HasSubstr("each value must be a single value"));
}

TEST(SweepSection, RefusesAnAxisWrittenTwice) {
  const ConfigError e = refusal(
      "sweep:\n"
      "  grid:\n"
      "    seed: [1, 2]\n"
      "    seed: [3]\n");
  EXPECT_EQ(describe(e.where()), "s.yaml:4:5");
  EXPECT_EQ(e.key(), "sweep.grid.seed");
  EXPECT_THAT(e.what(), HasSubstr("duplicate key (also at s.yaml:3:5)"));
}

TEST(SweepSection, RefusesASweepOfNothing) {
  const ConfigError e = refusal("sweep: {}\n");
  EXPECT_EQ(describe(e.where()), "s.yaml:1:8");
  EXPECT_EQ(e.key(), "sweep");
  EXPECT_THAT(e.what(), HasSubstr("sweeps nothing"));
}

}  // namespace
}  // namespace evocpg::config

// The `sweep:` section read on its own: its axes as written, and each refusal at its line.
#include "core/config/sweep_section.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "core/config/config_error.hpp"
#include "tests/core/config/refusal_case.hpp"

namespace evocpg::config {
namespace {

using ::testing::HasSubstr;

Sweep parsed(const std::string& yaml) {
  WrittenKeys written;
  return parse_sweep_section(YAML::Load(yaml)["sweep"], "s.yaml", written);
}

ConfigError refusal(const std::string& yaml) {
  return testing::refusal_of(parsed, yaml);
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

using testing::RefusalCase;

class SweepSectionRefusal : public ::testing::TestWithParam<RefusalCase> {};

// Each refusal names the file and line (or column), the key, and what is wrong.
TEST_P(SweepSectionRefusal, NamesItsPlaceItsKeyAndWhy) {
  testing::expect_refused_as(refusal(GetParam().yaml), GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    Refuses, SweepSectionRefusal,
    ::testing::Values(
        RefusalCase{"ZippedListsOfDifferentLengths",
                    "sweep:\n"
                    "  zip:\n"
                    "    seed: [1, 2, 3]\n"
                    "    cpg.tau: [1.0, 1.5]\n",
                    "s.yaml:4:5",
                    "sweep.zip.cpg.tau",
                    {"zipped lists must have one length: 2 values here, 3 in seed"}},
        RefusalCase{"AKeySweptInGridAndZip",
                    "sweep:\n"
                    "  grid:\n"
                    "    seed: [1, 2]\n"
                    "  zip:\n"
                    "    seed: [3, 4]\n",
                    "s.yaml:5:5",
                    "sweep.zip.seed",
                    {"swept twice, in grid and zip (also at s.yaml:3:5)"}},
        RefusalCase{"AKindOtherThanGridOrZip",
                    "sweep:\n"
                    "  grdi:\n"
                    "    seed: [1, 2]\n",
                    "s.yaml:2:3",
                    "sweep.grdi",
                    {"unknown key (expected grid or zip)"}},
        RefusalCase{"AnAxisThatIsNotANonEmptyList",
                    "sweep:\n"
                    "  grid:\n"
                    "    seed: []\n",
                    "s.yaml:3:5",
                    "sweep.grid.seed",
                    {"expected a non-empty list of values"}},
        RefusalCase{"AValueThatIsAList",
                    "sweep:\n"
                    "  grid:\n"
                    "    seed: [1, [2, 3]]\n",
                    "s.yaml:3:",
                    "sweep.grid.seed",
                    {"each value must be a single value"}},
        RefusalCase{"AnAxisWrittenTwice",
                    "sweep:\n"
                    "  grid:\n"
                    "    seed: [1, 2]\n"
                    "    seed: [3]\n",
                    "s.yaml:4:5",
                    "sweep.grid.seed",
                    {"duplicate key (also at s.yaml:3:5)"}},
        RefusalCase{"ASweepOfNothing", "sweep: {}\n", "s.yaml:1:8", "sweep", {"sweeps nothing"}}),
    testing::refusal_case_name);

}  // namespace
}  // namespace evocpg::config

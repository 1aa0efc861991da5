// Where the robot model and configs are found: the source tree for a program of the build tree,
// EVOCPG_DATA_DIR over everything. (Installed programs are tests/install's.)
#include "core/data/data_directory.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "tests/core/data/scoped_environment_variable.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(DataDirectory, AProgramOfTheBuildTreeReadsItsSources) {
  EXPECT_EQ(fs::weakly_canonical(evocpg::data_directory()),
            fs::weakly_canonical(EVOCPG_SOURCE_DIR));
  EXPECT_TRUE(fs::is_regular_file(evocpg::builtin_robot_model()));
  EXPECT_EQ(evocpg::builtin_robot_model().filename(), "hsr_ix.urdf");
}

TEST(DataDirectory, EnvironmentChoosesAnother) {
  const fs::path chosen = fs::temp_directory_path() / "evocpg-data-directory-test";
  fs::remove_all(chosen);
  fs::create_directories(chosen / "sim/models");
  std::ofstream(chosen / "sim/models/hsr_ix.urdf") << "<robot/>";
  {
    const evocpg::testing::ScopedEnvironmentVariable use("EVOCPG_DATA_DIR", chosen);
    EXPECT_EQ(evocpg::data_directory(), chosen);
    EXPECT_EQ(evocpg::builtin_robot_model(), chosen / "sim/models/hsr_ix.urdf");
  }
  fs::remove_all(chosen);
}

TEST(DataDirectory, AChosenDirectoryWithoutTheModelIsRefusedByName) {
  const fs::path empty = fs::temp_directory_path() / "evocpg-data-directory-empty";
  fs::create_directories(empty);
  const evocpg::testing::ScopedEnvironmentVariable use("EVOCPG_DATA_DIR", empty);
  try {
    (void)evocpg::data_directory();
    FAIL() << "an empty EVOCPG_DATA_DIR was accepted";
  } catch (const std::runtime_error& error) {
    EXPECT_THAT(error.what(), HasSubstr("EVOCPG_DATA_DIR=" + empty.string()));
    EXPECT_THAT(error.what(), HasSubstr("sim/models/hsr_ix.urdf"));
  }
  fs::remove_all(empty);
}

}  // namespace

// Where evocpg's modules are found: below the build tree for a program of the build tree,
// EVOCPG_MODULE_DIR over everything, and a missing one named with the places looked at.
// (Installed programs are tests/install's.)
#include "core/data/module_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "tests/core/data/scoped_environment_variable.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(ModuleFile, AProgramOfTheBuildTreeFindsTheModulesBuiltThere) {
  const fs::path pagmo = evocpg::module_file("evocpg_pagmo.so");
  EXPECT_TRUE(fs::is_regular_file(pagmo));
  EXPECT_EQ(pagmo.parent_path().filename(), "evocpg");
}

TEST(ModuleFile, EnvironmentChoosesAnotherAndAMissingModuleIsNamedWithWhereItWasLookedFor) {
  const fs::path chosen = fs::temp_directory_path() / "evocpg-module-file-test";
  fs::remove_all(chosen);
  fs::create_directories(chosen);
  std::ofstream(chosen / "evocpg_pagmo.so") << "";
  {
    const evocpg::testing::ScopedEnvironmentVariable use("EVOCPG_MODULE_DIR", chosen);
    EXPECT_EQ(evocpg::module_file("evocpg_pagmo.so"), chosen / "evocpg_pagmo.so");
    try {
      (void)evocpg::module_file("evocpg_other.so");
      FAIL() << "a module that is not there was found";
    } catch (const std::runtime_error& error) {
      EXPECT_THAT(error.what(), HasSubstr("evocpg_other.so"));
      EXPECT_THAT(error.what(), HasSubstr(chosen.string()));
      EXPECT_THAT(error.what(), HasSubstr("EVOCPG_MODULE_DIR"));
    }
  }
  fs::remove_all(chosen);
}

}  // namespace

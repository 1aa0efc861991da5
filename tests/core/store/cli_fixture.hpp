#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "tests/core/store/command.hpp"

namespace evocpg::testing {

// A test that runs evocpg in a scratch directory of its own (fresh_test_directory), which is
// kept when the test fails, for what its runs left there.
class CliFixture : public ::testing::Test {
 protected:
  explicit CliFixture(std::string prefix) : prefix_(std::move(prefix)) {}
  void SetUp() override { dir_ = fresh_test_directory(prefix_); }
  void TearDown() override {
    if (!HasFailure()) std::filesystem::remove_all(dir_);
  }

  // `evocpg ARGS`, its output in log() alone.
  int evocpg(const std::vector<std::string>& arguments) {
    std::filesystem::remove(log());
    return run_evocpg(arguments, log());
  }
  std::filesystem::path log() const { return dir_ / "evocpg.log"; }

  std::filesystem::path dir_;

 private:
  std::string prefix_;
};

}  // namespace evocpg::testing

// RunLock: one writer per directory, released by the kernel however the holder ends.
#include "core/store/run_lock.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <optional>
#include <string>

#include "core/store/bad_store_error.hpp"
#include "tests/core/store/command.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string this_host() {
  char name[256] = {};
  gethostname(name, sizeof name - 1);
  return name;
}

class RunLockTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = fresh_test_directory("evocpg-lock"); }
  void TearDown() override { fs::remove_all(dir_); }

  // The message a second writer gets, or nothing when it got the lock.
  std::optional<std::string> refusal() const {
    try {
      const store::RunLock second(dir_);
    } catch (const store::BadStoreError& e) {
      return e.what();
    }
    return std::nullopt;
  }

  fs::path dir_;
};

TEST_F(RunLockTest, ASecondWriterIsRefusedWithTheHoldersPidAndHost) {
  const store::RunLock first(dir_);
  const std::optional<std::string> message = refusal();
  ASSERT_TRUE(message.has_value());
  EXPECT_THAT(*message, HasSubstr(dir_.string() + " is being written by pid " +
                                  std::to_string(getpid()) + " on " + this_host()));
}

TEST_F(RunLockTest, IsFreeAgainOnceReleased) {
  { const store::RunLock first(dir_); }
  EXPECT_EQ(refusal(), std::nullopt);
}

TEST_F(RunLockTest, ReadersTellWhetherItIsHeldWithoutTakingIt) {
  EXPECT_FALSE(store::RunLock::held(dir_)) << "a directory without a lock file";
  {
    const store::RunLock first(dir_);
    const std::string text = read_text(store::RunLock::file(dir_));
    EXPECT_TRUE(store::RunLock::held(dir_));
    EXPECT_EQ(read_text(store::RunLock::file(dir_)), text);
  }
  EXPECT_FALSE(store::RunLock::held(dir_)) << "a released lock";
  EXPECT_EQ(refusal(), std::nullopt);
}

TEST_F(RunLockTest, AMovedLockIsStillHeld) {
  store::RunLock first(dir_);
  const store::RunLock moved(std::move(first));
  EXPECT_TRUE(refusal().has_value());
}

TEST_F(RunLockTest, IsFreeAtOnceWhenItsHolderIsKilled) {
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    close(ready[0]);
    const store::RunLock held(dir_);
    const char byte = 1;
    if (write(ready[1], &byte, 1) != 1) _exit(1);
    for (;;) pause();
  }
  close(ready[1]);
  char byte = 0;
  ASSERT_EQ(read(ready[0], &byte, 1), 1) << "the child did not take the lock";
  close(ready[0]);
  const std::optional<std::string> while_held = refusal();
  ASSERT_TRUE(while_held.has_value());
  EXPECT_THAT(*while_held, HasSubstr("pid " + std::to_string(child)));

  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  EXPECT_EQ(refusal(), std::nullopt);
}

TEST_F(RunLockTest, ADirectoryThatDoesNotExistIsNoRun) {
  try {
    const store::RunLock lock(dir_ / "missing");
    FAIL() << "locked a directory that does not exist";
  } catch (const store::BadStoreError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no run here"));
  }
  EXPECT_FALSE(fs::exists(dir_ / "missing"));
}

}  // namespace
}  // namespace evocpg::testing

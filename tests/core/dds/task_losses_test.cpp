// The failure policy's arithmetic: which losses of a task count as attempts against it.
#include "core/dds/task_losses.hpp"

#include <gtest/gtest.h>

namespace evocpg::dds {
namespace {

TEST(TaskLosses, LossesBeforeTheStartAreNoAttempts) {
  TaskLosses losses;
  for (int worker = 0; worker < 10; ++worker) {
    EXPECT_FALSE(losses.record(std::string("w").append(std::to_string(worker)), false,
                               "silent for its lease"));
  }
  EXPECT_EQ(losses.attempts_lost(), 0u);
  EXPECT_FALSE(losses.exhausted(1));
}

TEST(TaskLosses, StartedLossesOnDistinctWorkersExhaustTheAttempts) {
  TaskLosses losses;
  EXPECT_TRUE(losses.record("a", true, "silent for its lease"));
  EXPECT_FALSE(losses.record("x", false, "silent for its lease"));
  EXPECT_TRUE(losses.record("b", true, "no result for 3 s"));
  EXPECT_FALSE(losses.exhausted(3));
  EXPECT_TRUE(losses.record("c", true, "silent for its lease"));
  EXPECT_TRUE(losses.exhausted(3));
  EXPECT_EQ(losses.failure_reason(),
            "lost on 3 workers: a: silent for its lease; b: no result for 3 s; c: silent for its "
            "lease");
}

TEST(TaskLosses, OneWorkerLosingATaskTwiceIsOneAttempt) {
  TaskLosses losses;
  EXPECT_TRUE(losses.record("a", true, "no result for 3 s"));
  EXPECT_TRUE(losses.record("a", true, "silent for its lease"));
  EXPECT_EQ(losses.attempts_lost(), 1u);
  EXPECT_FALSE(losses.exhausted(2));
}

}  // namespace
}  // namespace evocpg::dds

// The threads every local evaluator of a sweep or an experiment shares.
#include "core/eval/evaluation_threads.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <latch>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace evocpg {
namespace {

TEST(EvaluationThreads, RunsEveryIndexOfEveryBatchOnceOnItsOwnThreads) {
  EvaluationThreads threads(3);
  ASSERT_EQ(threads.size(), 3);
  std::vector<std::atomic<int>> runs(4 * 25);
  std::mutex names_mutex;
  std::set<int> names;
  // Four callers at once, as four runs of a sweep: the batches share the three threads.
  std::vector<std::jthread> callers;
  for (int caller = 0; caller < 4; ++caller) {
    callers.emplace_back([&, caller] {
      threads.run(
          25,
          [&](std::size_t i, int thread) {
            ++runs[static_cast<std::size_t>(caller) * 25 + i];
            const std::lock_guard lock(names_mutex);
            names.insert(thread);
          },
          Cancellation::never());
    });
  }
  callers.clear();
  for (const auto& count : runs) EXPECT_EQ(count.load(), 1);
  for (const int name : names) EXPECT_TRUE(name >= 0 && name < 3) << name;
  threads.run(
      0, [](std::size_t, int) { FAIL() << "no index to run"; }, Cancellation::never());
}

TEST(EvaluationThreads, ABatchesThreadsAreSharedWhileAnotherBatchRuns) {
  EvaluationThreads threads(2);
  // A batch whose one task blocks until a second batch has run on the other thread: with a
  // thread per batch rather than shared ones this would never end.
  std::latch second_done(1);
  std::jthread first([&] {
    threads.run(
        1, [&](std::size_t, int) { second_done.wait(); }, Cancellation::never());
  });
  std::atomic<int> second_runs{0};
  threads.run(
      5, [&](std::size_t, int) { ++second_runs; }, Cancellation::never());
  second_done.count_down();
  first.join();
  EXPECT_EQ(second_runs.load(), 5);
}

TEST(EvaluationThreads, SkipsWhatHasNotStartedOnceCancelled) {
  EvaluationThreads threads(1);
  Cancellation skip;
  std::atomic<int> started{0};
  threads.run(
      100,
      [&](std::size_t i, int) {
        ++started;
        if (i == 4) skip.cancel();
      },
      skip);
  EXPECT_EQ(started.load(), 5);
}

TEST(EvaluationThreads, RethrowsTheFirstErrorToItsBatchAlone) {
  EvaluationThreads threads(1);
  std::atomic<int> started{0};
  EXPECT_THROW(threads.run(
                   50,
                   [&](std::size_t i, int) {
                     ++started;
                     if (i == 0) throw std::runtime_error("task 0 failed");
                   },
                   Cancellation::never()),
               std::runtime_error);
  EXPECT_EQ(started.load(), 1);
  // The threads go on serving other batches.
  std::atomic<int> after{0};
  threads.run(
      10, [&](std::size_t, int) { ++after; }, Cancellation::never());
  EXPECT_EQ(after.load(), 10);
}

}  // namespace
}  // namespace evocpg

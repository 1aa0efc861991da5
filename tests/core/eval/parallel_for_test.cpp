// The index pool behind the experiments' side-by-side walks and runs.
#include "core/eval/parallel_for.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace evocpg {
namespace {

TEST(ParallelFor, RunsEveryIndexExactlyOnce) {
  for (const int threads : {1, 3, 8}) {
    std::vector<std::atomic<int>> runs(37);
    parallel_for(runs.size(), threads, [&](std::size_t i) { ++runs[i]; });
    for (const auto& count : runs) EXPECT_EQ(count.load(), 1) << threads;
  }
  parallel_for(0, 4, [](std::size_t) { FAIL() << "no index to run"; });
}

TEST(ParallelFor, RethrowsTheFirstErrorAndStopsHandingOutIndices) {
  std::atomic<int> started{0};
  EXPECT_THROW(parallel_for(1000, 1,
                            [&](std::size_t i) {
                              ++started;
                              if (i == 3) throw std::runtime_error("walk 3 failed");
                            }),
               std::runtime_error);
  EXPECT_EQ(started.load(), 4);
}

TEST(ParallelFor, AStopHandsOutNoFurtherIndexAndReturnsNormally) {
  Cancellation stop;
  std::atomic<int> started{0};
  parallel_for(
      1000, 1,
      [&](std::size_t i) {
        ++started;
        if (i == 5) stop.cancel();
      },
      &stop);
  EXPECT_EQ(started.load(), 6);
}

}  // namespace
}  // namespace evocpg

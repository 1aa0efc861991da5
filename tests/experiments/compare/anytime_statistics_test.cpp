// The statistics of the optimiser comparison: quartiles, anytime curves and evaluations to
// a target, on traces whose answers are known.
#include "experiments/compare/anytime_statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace evocpg::compare {
namespace {

RunTrace trace(std::vector<double> best_so_far, double wall_time_s = 1.0, int batch = 1) {
  return {"p", "opt", 1, std::move(best_so_far), wall_time_s, batch, ""};
}

TEST(Quartiles, InterpolateBetweenOrderStatisticsAsRType7) {
  const Quartiles q = quartiles({4.0, 1.0, 3.0, 2.0});  // sorted 1 2 3 4
  EXPECT_DOUBLE_EQ(q.q25, 1.75);
  EXPECT_DOUBLE_EQ(q.median, 2.5);
  EXPECT_DOUBLE_EQ(q.q75, 3.25);
  const Quartiles one = quartiles({7.0});
  EXPECT_EQ(one.q25, 7.0);
  EXPECT_EQ(one.q75, 7.0);
  EXPECT_THROW(quartiles({}), std::invalid_argument);
}

// Runs that never reached a target count as infinitely many evaluations: a quartile that
// falls on a finite order statistic is that statistic, and one between infinities is
// infinite, never NaN from 0 * inf.
TEST(Quartiles, InfiniteValuesNeverMakeANaN) {
  const Quartiles q = quartiles({HUGE_VAL, 3.0, 3.0});  // sorted 3 3 inf
  EXPECT_EQ(q.median, 3.0);
  EXPECT_EQ(q.q75, HUGE_VAL);
  const Quartiles five = quartiles({1.0, 2.0, 5.0, HUGE_VAL, HUGE_VAL});
  EXPECT_EQ(five.median, 5.0);
  EXPECT_EQ(five.q75, HUGE_VAL);
  EXPECT_EQ(five.q25, 2.0);
}

TEST(AnytimeCurve, ARunThatStoppedEarlyKeepsItsLastBest) {
  const RunTrace run = trace({5.0, 3.0, 3.0, 1.0});
  EXPECT_EQ(best_after(run, 1), 5.0);
  EXPECT_EQ(best_after(run, 3), 3.0);
  EXPECT_EQ(best_after(run, 100), 1.0);
  EXPECT_TRUE(std::isnan(best_after(trace({}), 10)));
}

TEST(AnytimeCurve, EvaluationsToTargetCountFromOneInEitherDirection) {
  const RunTrace falling = trace({5.0, 3.0, 2.0, 1.0});
  EXPECT_EQ(evaluations_to_target(falling, 2.0, true), 3);
  EXPECT_EQ(evaluations_to_target(falling, 0.5, true), std::nullopt);
  const RunTrace rising = trace({1.0, 4.0, 9.0});
  EXPECT_EQ(evaluations_to_target(rising, 4.0, false), 2);
  EXPECT_EQ(evaluations_to_target(rising, 10.0, false), std::nullopt);
}

TEST(AnytimeCurve, CheckpointsAreLogSpacedDistinctAndEndAtTheBudget) {
  const std::vector<int> points = checkpoints(1000, 4);
  EXPECT_EQ(points, (std::vector<int>{1, 10, 100, 1000}));
  const std::vector<int> dense = checkpoints(5, 20);  // more points than evaluations
  EXPECT_EQ(dense, (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_EQ(checkpoints(2020, 7).back(), 2020);
}

TEST(Summary, OfThreeSeeds) {
  const std::vector<RunTrace> runs{trace({4.0, 2.0, 0.5}, 3.0, 20), trace({3.0, 3.0}, 1.0, 1),
                                   trace({6.0, 1.0, 0.1}, 2.0, 20)};
  const OptimizerSummary summary = summarize(runs, 1.0, true, 3);
  EXPECT_EQ(summary.optimizer, "opt");
  EXPECT_EQ(summary.runs, 3);
  EXPECT_EQ(summary.final_best.median, 0.5);  // finals 0.5, 3 (stopped early), 0.1
  EXPECT_EQ(summary.reached, 2);
  ASSERT_TRUE(summary.median_evaluations_to_target.has_value());
  EXPECT_EQ(*summary.median_evaluations_to_target, 3.0);  // 3, inf, 2
  EXPECT_EQ(summary.median_wall_time_s, 2.0);
  EXPECT_EQ(summary.median_evaluations, 3.0);
  EXPECT_EQ(summary.largest_batch, 20);
  // Most runs short of the target: no median count.
  EXPECT_FALSE(summarize(runs, 0.2, true, 3).median_evaluations_to_target.has_value());
}

}  // namespace
}  // namespace evocpg::compare

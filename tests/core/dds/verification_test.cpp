// evaluator.verify's rules: which results are computed a second time, and when two
// computations agree (the scheduler's part is in task_scheduler_test.cpp).
#include "core/dds/verification.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/eval/seeding.hpp"

namespace evocpg::dds {
namespace {

TEST(Verification, ChoiceIsTheSeedsAndGrowsWithTheFraction) {
  int at_5 = 0;
  int at_20 = 0;
  constexpr int tasks = 20000;
  for (int i = 0; i < tasks; ++i) {
    const std::uint64_t seed = derive_seed(7, static_cast<std::uint64_t>(i / 100), i % 100);
    const bool low = chosen_for_verification(seed, 0.05);
    const bool high = chosen_for_verification(seed, 0.2);
    EXPECT_EQ(low, chosen_for_verification(seed, 0.05)) << "the same seed, the same choice";
    EXPECT_TRUE(!low || high) << "a task chosen at 5 % is chosen at 20 % too";
    EXPECT_FALSE(chosen_for_verification(seed, 0.0));
    EXPECT_TRUE(chosen_for_verification(seed, 1.0));
    at_5 += low ? 1 : 0;
    at_20 += high ? 1 : 0;
  }
  // Binomial: within five standard deviations of the fraction.
  EXPECT_NEAR(at_5, 0.05 * tasks, 5 * std::sqrt(0.05 * 0.95 * tasks));
  EXPECT_NEAR(at_20, 0.2 * tasks, 5 * std::sqrt(0.2 * 0.8 * tasks));
}

TEST(Verification, ComputationsAgreeBitForBitButForWallTimes) {
  const Evaluation base{1.5, EvalStatus::ok, "", {{"f_p", 0.25}, {"wall_time", 3.0}}};
  Evaluation other = base;
  other.metrics["wall_time"] = 4.0;
  other.metrics["wall_time_physics"] = 1.0;
  EXPECT_TRUE(same_evaluation(base, other)) << evaluation_difference(base, other);
  other.fitness = std::nextafter(base.fitness, 2.0);
  EXPECT_NE(evaluation_difference(base, other).find("fitness"), std::string::npos);
  other = base;
  other.metrics["f_p"] = -0.0 + std::nextafter(0.25, 0.0);
  EXPECT_NE(evaluation_difference(base, other).find("metric f_p"), std::string::npos);
  other = base;
  other.status = EvalStatus::physics_diverged;
  EXPECT_FALSE(same_evaluation(base, other));
  other = base;
  other.metrics.erase("f_p");
  EXPECT_FALSE(same_evaluation(base, other));
  const Evaluation nan{std::numeric_limits<double>::quiet_NaN(), EvalStatus::ok, "", {}};
  EXPECT_TRUE(same_evaluation(nan, nan)) << "the same bits, though NaN != NaN";
}

}  // namespace
}  // namespace evocpg::dds

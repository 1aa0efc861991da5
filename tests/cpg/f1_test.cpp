#include "cpg/f1.hpp"

#include <gtest/gtest.h>

namespace evocpg::cpg {
namespace {

TEST(F1, PaperWeightsAreNearOptimal) {
  const Evaluation e = evaluate_f1(MatsuokaParams{}, 0.4, F1Params{});
  ASSERT_EQ(e.status, EvalStatus::ok) << e.reason;
  EXPECT_LT(e.fitness, 1e-3);
  EXPECT_NEAR(e.metrics.at("phase_lag_fraction"), 0.25, 1e-3);
  EXPECT_NEAR(e.metrics.at("phase_lag"), e.metrics.at("period") / 4.0, 1e-3);
  EXPECT_NEAR(e.metrics.at("amplitude_12"), 1.0, 1e-3);
  EXPECT_NEAR(e.metrics.at("amplitude_34"), 1.0, 1e-3);
}

TEST(F1, MovingOffTheRidgeCostsAmplitude) {
  MatsuokaParams off;
  off.w2 = -3.0;  // w1 + w2 = 1.7, far from the ridge w1 + w2 ~ 0.8
  const Evaluation e = evaluate_f1(off, 0.4, F1Params{});
  ASSERT_EQ(e.status, EvalStatus::ok) << e.reason;
  EXPECT_GT(e.fitness, 0.1);
  EXPECT_LT(e.metrics.at("amplitude_12"), 0.95);
}

TEST(F1, FixedPointGetsThePenalty) {
  MatsuokaParams dead;
  dead.w1 = 0.0;
  dead.w2 = -8.0;  // strong excitation between the pairs: the network settles
  F1Params f1;
  f1.penalty = 123.0;
  const Evaluation e = evaluate_f1(dead, 0.4, f1);
  EXPECT_EQ(e.status, EvalStatus::no_oscillation);
  EXPECT_EQ(e.fitness, 123.0);
  EXPECT_FALSE(e.reason.empty());
}

TEST(F1, DoubleSupportShareGrowsWithTheBand) {
  double previous = -1.0;
  for (const double uz : {0.0, 0.2, 0.4, 0.6, 0.8}) {
    const Evaluation e = evaluate_f1(MatsuokaParams{}, uz, F1Params{});
    const double share = e.metrics.at("ds_fraction");
    if (uz == 0.0) {
      EXPECT_LT(share, 1e-3);
    }
    EXPECT_GT(share, previous) << "u_z = " << uz;
    previous = share;
  }
  EXPECT_GT(previous, 0.5);
}

}  // namespace
}  // namespace evocpg::cpg

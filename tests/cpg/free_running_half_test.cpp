#include "cpg/free_running_half.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "cpg/f1.hpp"
#include "cpg/limit_cycle.hpp"

namespace evocpg::cpg {
namespace {

MatsuokaParams weights(double w1, double w2) {
  MatsuokaParams p;
  p.w1 = w1;
  p.w2 = w2;
  return p;
}

// The reduction rests on Table I's symmetry between the halves; a change of Table I that
// broke it must fail here.
TEST(FreeRunningHalf, TableIIsSymmetricBetweenTheHalves) {
  for (const double w1 : {0.0, 1.5, 4.718, 8.0}) {
    const CpgWeights w = weight_matrix(w1, -0.8 * w1 - 0.3);
    EXPECT_TRUE((w.bottomRightCorner<4, 4>() == w.topLeftCorner<4, 4>())) << w;
    EXPECT_TRUE((w.bottomLeftCorner<4, 4>() == w.topRightCorner<4, 4>())) << w;
  }
  const CpgState start = table_ii_initial_state();
  EXPECT_TRUE((start.u.head<4>() == start.u.tail<4>()));
  EXPECT_TRUE((start.v.head<4>() == start.v.tail<4>()));
}

TEST(FreeRunningHalf, FollowsNeuronsOneToFourOfTheEightNeuronNetwork) {
  for (const auto& [w1, w2] : {std::pair{4.718, -3.907}, {7.5, -6.6}, {1.0, -0.8}}) {
    const MatsuokaParams params = weights(w1, w2);
    const CpgNetwork full = make_cpg_network(params);
    const FreeRunningHalf half = make_free_running_half(params);
    CpgState full_state = table_ii_initial_state();
    FreeRunningHalfState half_state = table_ii_half_state();
    const double dt = 2e-3;
    double worst = 0.0;
    for (int step = 0; step < 30000; ++step) {  // 60 tau
      full_state = rk4_step(full, full_state, CpgVector::Zero().eval(), dt);
      half_state = rk4_step(half, half_state, dt);
      worst = std::max({worst, (full_state.u.head<4>().array() - half_state.u).abs().maxCoeff(),
                        (full_state.v.head<4>().array() - half_state.v).abs().maxCoeff()});
    }
    EXPECT_LT(worst, 1e-9) << "w1 = " << w1 << ", w2 = " << w2;
  }
}

// f1 on the reduction equals f1 on all eight neurons over Table I's search space (a 1.0 grid
// of w1 in [0, 8], w2 in [-8, 0]): same status everywhere, the same limit cycle where it
// oscillates.
TEST(FreeRunningHalf, GivesTheEightNeuronF1OverTheSearchSpace) {
  F1Params half;
  F1Params full;
  full.mirrored_half = false;
  int oscillating = 0;
  for (int i = 0; i <= 8; ++i) {
    for (int j = 0; j <= 8; ++j) {
      const MatsuokaParams params = weights(i, -j);
      const Evaluation a = evaluate_f1(params, 0.4, full);
      const Evaluation b = evaluate_f1(params, 0.4, half);
      ASSERT_EQ(a.status, b.status) << "w1 = " << i << ", w2 = " << -j << ": " << b.reason;
      if (a.status != EvalStatus::ok) continue;
      ++oscillating;
      EXPECT_NEAR(a.fitness, b.fitness, 1e-8);
      for (const char* metric : {"period", "phase_lag", "amplitude_12", "amplitude_34"}) {
        EXPECT_NEAR(a.metrics.at(metric), b.metrics.at(metric), 1e-8)
            << metric << " at w1 = " << i << ", w2 = " << -j;
      }
      EXPECT_EQ(a.metrics.at("ds_fraction"), b.metrics.at("ds_fraction"));
    }
  }
  EXPECT_GT(oscillating, 10);
}

}  // namespace
}  // namespace evocpg::cpg

#include "cpg/matsuoka.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "cpg/limit_cycle.hpp"
#include "cpg/oscillation_analysis.hpp"

namespace evocpg::cpg {
namespace {

constexpr double kTau = 1.0;
constexpr double kTauAdapt = 2.0;  // tau / tau' = 1/2 as in the paper
constexpr double kBeta = 2.5;      // band 1 + tau/tau' = 1.5 < w < 1 + beta = 3.5

struct HalfCentreRun {
  OscillationAnalysis analysis;
  NeuronVector<2> final_outputs;
};

HalfCentreRun run_half_centre(double mutual_weight) {
  const MatsuokaNetwork<2> network = make_half_centre(kTau, kTauAdapt, kBeta, 1.0, mutual_weight);
  MatsuokaState<2> state;
  state.u << 0.1, 0.0;  // a small asymmetry so the symmetric fixed point can be left
  const double dt = 1e-3;
  const NeuronVector<2> no_feed = NeuronVector<2>::Zero();
  std::vector<double> window;
  for (int step = 0; step < 300000; ++step) {
    if (step >= 200000) {
      const NeuronVector<2> y = outputs(state);
      window.push_back(y[0] - y[1]);
    }
    state = rk4_step(network, state, no_feed, dt);
  }
  return {analyse_oscillation(window, dt, 200.0, OscillationCriteria{}), outputs(state)};
}

TEST(HalfCentre, OscillatesInsideTheBand) {
  for (const double w : {1.6, 2.0, 2.5, 3.0, 3.4}) {
    const HalfCentreRun run = run_half_centre(w);
    EXPECT_TRUE(run.analysis.oscillating) << "w = " << w << ": " << run.analysis.reason;
  }
}

TEST(HalfCentre, DecaysToTheSymmetricFixedPointBelowTheBand) {
  for (const double w : {1.0, 1.4}) {
    const HalfCentreRun run = run_half_centre(w);
    EXPECT_FALSE(run.analysis.oscillating) << "w = " << w;
    EXPECT_NEAR(run.final_outputs[0], run.final_outputs[1], 1e-6) << "w = " << w;
    EXPECT_GT(run.final_outputs[0], 0.0);
  }
}

TEST(HalfCentre, OneNeuronWinsAboveTheBand) {
  for (const double w : {3.6, 4.5}) {
    const HalfCentreRun run = run_half_centre(w);
    EXPECT_FALSE(run.analysis.oscillating) << "w = " << w;
    const double winner = std::max(run.final_outputs[0], run.final_outputs[1]);
    const double loser = std::min(run.final_outputs[0], run.final_outputs[1]);
    EXPECT_GT(winner, 0.1) << "w = " << w;
    EXPECT_EQ(loser, 0.0) << "w = " << w;
  }
}

TEST(WeightMatrix, MatchesTableOne) {
  const double w1 = 4.718;
  const double w2 = -3.907;
  const CpgWeights w = weight_matrix(w1, w2);
  // Spot checks in the paper's one-based notation, then the count of non-zero entries.
  EXPECT_EQ(w(0, 1), 2.0);  // w_12
  EXPECT_EQ(w(7, 6), 2.0);  // w_87
  EXPECT_EQ(w(0, 5), 0.5);  // w_16
  EXPECT_EQ(w(6, 3), 0.5);  // w_74
  EXPECT_EQ(w(0, 2), w1);   // w_13
  EXPECT_EQ(w(0, 3), w2);   // w_14
  EXPECT_EQ(w(2, 0), w2);   // w_31
  EXPECT_EQ(w(2, 1), w1);   // w_32
  EXPECT_EQ(w(7, 4), w1);   // w_85
  EXPECT_EQ(w(7, 5), w2);   // w_86
  EXPECT_EQ(w(0, 4), 0.0);  // w_15 is not in Table I
  EXPECT_EQ((w.array() != 0.0).count(), 32);
  EXPECT_EQ(w.diagonal().cwiseAbs().sum(), 0.0);
}

TEST(InitialState, IsTableTwoAndStartsWithLevelFeet) {
  const CpgState s = table_ii_initial_state();
  EXPECT_EQ(s.u[3], 0.8783);
  EXPECT_EQ(s.v[6], 0.2319);
  const CpgVector y = outputs(s);
  EXPECT_EQ(y[0] - y[1], 0.0);  // P_zl = P_zr = Z_c at t = 0 (eqs 4-5)
}

TEST(Rk4, ErrorFallsAtLeastQuadraticallyWithStep) {
  const CpgNetwork network = make_cpg_network(MatsuokaParams{});
  const auto run = [&network](double dt) {
    CpgState s = table_ii_initial_state();
    const auto steps = static_cast<int>(std::lround(5.0 / dt));
    for (int k = 0; k < steps; ++k) s = rk4_step(network, s, CpgVector::Zero().eval(), dt);
    return s;
  };
  const CpgState reference = run(1.0 / 32768);
  const auto error = [&](double dt) {
    const CpgState s = run(dt);
    return std::max((s.u - reference.u).cwiseAbs().maxCoeff(),
                    (s.v - reference.v).cwiseAbs().maxCoeff());
  };
  // The kinks of eq 3 make the convergence irregular and about second order globally; over
  // a factor 64 in dt the error must fall by at least 64^1.5 (first-order Euler would not).
  EXPECT_LT(error(1.0 / 4096), error(1.0 / 64) / 512.0);
  EXPECT_LT(error(1e-3), 1e-5);
}

LimitCycle cycle_for(double tau, double u0) {
  MatsuokaParams p;
  p.tau = tau;
  p.u0 = u0;
  return measure_limit_cycle(p, LimitCycleSettings{});
}

TEST(Network, AmplitudeIsProportionalToTonicInput) {
  const LimitCycle base = cycle_for(1.0, 1.0);
  const LimitCycle doubled = cycle_for(1.0, 2.0);
  ASSERT_TRUE(base.oscillating && doubled.oscillating);
  EXPECT_NEAR(doubled.amplitude_12 / base.amplitude_12, 2.0, 1e-4);
  EXPECT_NEAR(doubled.period, base.period, 1e-4);
}

TEST(Network, PeriodIsProportionalToTau) {
  const LimitCycle base = cycle_for(1.0, 1.0);
  const LimitCycle slow = cycle_for(1.7, 1.0);
  ASSERT_TRUE(base.oscillating && slow.oscillating);
  EXPECT_NEAR(slow.period / base.period, 1.7, 1e-4);
  EXPECT_NEAR(slow.amplitude_12, base.amplitude_12, 1e-4);
}

TEST(Network, PaperWeightsGiveAQuarterPeriodLagAndUnitAmplitude) {
  const LimitCycle cycle = measure_limit_cycle(MatsuokaParams{}, LimitCycleSettings{});
  ASSERT_TRUE(cycle.oscillating) << cycle.reason;
  EXPECT_NEAR(cycle.phase_lag / cycle.period, 0.25, 0.0025);
  EXPECT_NEAR(cycle.amplitude_12, 1.0, 1e-3);
  EXPECT_NEAR(cycle.amplitude_34, 1.0, 1e-3);
  EXPECT_NEAR(cycle.period, 1.4704, 1e-3);  // s at tau = 1
}

TEST(Network, SecondHalfMirrorsTheFirst) {
  // Table I and II are symmetric under 1-4 <-> 5-8, so y5..y8 track y1..y4 (the gait code
  // reads them separately all the same).
  const CpgNetwork network = make_cpg_network(MatsuokaParams{});
  CpgState s = table_ii_initial_state();
  for (int k = 0; k < 5000; ++k) s = rk4_step(network, s, CpgVector::Zero().eval(), 1e-3);
  EXPECT_LT((s.u.head<4>() - s.u.tail<4>()).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace evocpg::cpg

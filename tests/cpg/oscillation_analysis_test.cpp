#include "cpg/oscillation_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace evocpg::cpg {
namespace {

std::vector<double> sampled(double dt, double duration, auto signal) {
  std::vector<double> out;
  for (int k = 0; k * dt <= duration; ++k) out.push_back(signal(k * dt));
  return out;
}

TEST(OscillationAnalysis, SineGivesPeriodAmplitudeAndPeakTimes) {
  const double period = 1.37;
  const double dt = 0.01;
  const auto x = sampled(dt, 20.0, [&](double t) {
    return 0.3 + 0.8 * std::sin(2.0 * std::numbers::pi * t / period);
  });
  const OscillationAnalysis a = analyse_oscillation(x, dt, 5.0, OscillationCriteria{});
  ASSERT_TRUE(a.oscillating) << a.reason;
  EXPECT_NEAR(a.period, period, 1e-5);  // sub-sample: dt is 0.7% of the period
  EXPECT_NEAR(a.amplitude, 0.8, 1e-3);
  EXPECT_NEAR(a.mean, 0.3, 1e-3);
  // The window starts at the mid level going up, so the first maximum (t = 5 + period / 4)
  // has no trough before it and is skipped: the first reported is one period later.
  EXPECT_NEAR(a.maxima_times.front(), 5.0 + 1.25 * period, 1e-5);
  EXPECT_NEAR(a.maxima_times[1] - a.maxima_times[0], period, 1e-5);
}

TEST(OscillationAnalysis, DecayingSpiralIsNotAnOscillation) {
  const double dt = 0.01;
  const auto x =
      sampled(dt, 30.0, [](double t) { return std::exp(-0.05 * t) * std::sin(4.0 * t); });
  const OscillationAnalysis a = analyse_oscillation(x, dt, 0.0, OscillationCriteria{});
  EXPECT_FALSE(a.oscillating);
  EXPECT_NE(a.reason.find("decays"), std::string::npos) << a.reason;
}

TEST(OscillationAnalysis, GrowingSwingIsNotAnOscillation) {
  const double dt = 0.01;
  const auto x = sampled(dt, 30.0, [](double t) { return (1.0 + 0.05 * t) * std::sin(4.0 * t); });
  const OscillationAnalysis a = analyse_oscillation(x, dt, 0.0, OscillationCriteria{});
  EXPECT_FALSE(a.oscillating);
  EXPECT_NE(a.reason.find("grows"), std::string::npos) << a.reason;
}

TEST(OscillationAnalysis, ConstantSignalIsAFixedPoint) {
  const std::vector<double> x(1000, 0.7);
  const OscillationAnalysis a = analyse_oscillation(x, 0.01, 0.0, OscillationCriteria{});
  EXPECT_FALSE(a.oscillating);
  EXPECT_NE(a.reason.find("fixed point"), std::string::npos) << a.reason;
}

TEST(OscillationAnalysis, TooFewCyclesIsRejected) {
  const double dt = 0.01;
  const auto x = sampled(dt, 2.5, [](double t) { return std::sin(2.0 * std::numbers::pi * t); });
  const OscillationAnalysis a = analyse_oscillation(x, dt, 0.0, OscillationCriteria{});
  EXPECT_FALSE(a.oscillating);
  EXPECT_NE(a.reason.find("maxima"), std::string::npos) << a.reason;
}

TEST(OscillationAnalysis, NonFiniteSignalIsRejected) {
  std::vector<double> x(1000, 0.0);
  x[500] = std::nan("");
  const OscillationAnalysis a = analyse_oscillation(x, 0.01, 0.0, OscillationCriteria{});
  EXPECT_FALSE(a.oscillating);
}

}  // namespace
}  // namespace evocpg::cpg

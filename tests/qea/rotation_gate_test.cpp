#include "qea/rotation_gate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "qea/qbit.hpp"

namespace evocpg::qea {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kStep = 0.01 * kPi;

TEST(RotationGate, TableIndexIsXTimesFourPlusBTimesTwoPlusC) {
  EXPECT_EQ(rotation_table_index(false, false, false), 0);
  EXPECT_EQ(rotation_table_index(false, true, false), 2);
  EXPECT_EQ(rotation_table_index(true, false, false), 4);
  EXPECT_EQ(rotation_table_index(true, true, true), 7);
}

class RotationGateQuadrant : public ::testing::TestWithParam<int> {};

// In every quadrant a positive angle raises |beta|^2 and a negative one lowers it, which is
// what the quadrant sign rule of Han & Kim 2002 is for.
TEST_P(RotationGateQuadrant, PositiveDeltaRaisesProbabilityOfOne) {
  const double theta = kPi / 8.0 + GetParam() * kPi / 2.0;
  const double expected_sign = GetParam() % 2 == 0 ? 1.0 : -1.0;  // quadrants I, III: +1
  EXPECT_EQ(rotation_sign(std::cos(theta), std::sin(theta), kStep), expected_sign);

  const double raised = apply_rotation_gate(theta, kStep);
  const double lowered = apply_rotation_gate(theta, -kStep);
  EXPECT_DOUBLE_EQ(raised, theta + expected_sign * kStep);
  EXPECT_GT(probability_of_one(raised), probability_of_one(theta));
  EXPECT_LT(probability_of_one(lowered), probability_of_one(theta));
}

INSTANTIATE_TEST_SUITE_P(AllQuadrants, RotationGateQuadrant, ::testing::Values(0, 1, 2, 3));

TEST(RotationGate, AtAPoleOnlyRotatesAway) {
  // |0>: beta == 0
  EXPECT_EQ(rotation_sign(1.0, 0.0, kStep), 1.0);
  EXPECT_EQ(rotation_sign(1.0, 0.0, -kStep), 0.0);
  EXPECT_EQ(rotation_sign(-1.0, 0.0, kStep), 1.0);
  EXPECT_EQ(rotation_sign(-1.0, 0.0, -kStep), 0.0);
  // |1>: alpha == 0
  EXPECT_EQ(rotation_sign(0.0, 1.0, kStep), 0.0);
  EXPECT_EQ(rotation_sign(0.0, 1.0, -kStep), 1.0);
  EXPECT_EQ(rotation_sign(0.0, -1.0, kStep), 0.0);
  EXPECT_EQ(rotation_sign(0.0, -1.0, -kStep), 1.0);

  EXPECT_EQ(apply_rotation_gate(0.0, -kStep), 0.0);
  EXPECT_EQ(apply_rotation_gate(0.0, kStep), kStep);
  EXPECT_GT(probability_of_one(apply_rotation_gate(0.0, kStep)), 0.0);
}

TEST(RotationGate, ZeroDeltaIsIdentity) {
  EXPECT_EQ(apply_rotation_gate(1.234, 0.0), 1.234);
}

TEST(HEpsilonGate, KeepsBothProbabilitiesWithinEpsilon) {
  constexpr double kEpsilon = 0.02;
  constexpr double kRoundOff = 1e-12;
  for (int step = -400; step <= 400; ++step) {
    const double theta = step * kPi / 200.0 + 1e-3;
    const double clamped = apply_h_epsilon(theta, kEpsilon);
    const double one = probability_of_one(clamped);
    EXPECT_GE(one, kEpsilon - kRoundOff) << theta;
    EXPECT_LE(one, 1.0 - kEpsilon + kRoundOff) << theta;
    // Same quadrant, so the next rotation's sign rule is unchanged.
    EXPECT_EQ(std::signbit(std::cos(clamped)), std::signbit(std::cos(theta))) << theta;
    EXPECT_EQ(std::signbit(std::sin(clamped)), std::signbit(std::sin(theta))) << theta;
    const double original = probability_of_one(theta);
    if (original >= kEpsilon && original <= 1.0 - kEpsilon) {
      EXPECT_EQ(clamped, theta);
    }
  }
}

TEST(HEpsilonGate, ClampsPolesToEpsilon) {
  EXPECT_NEAR(probability_of_one(apply_h_epsilon(0.0, 0.01)), 0.01, 1e-15);
  EXPECT_NEAR(probability_of_one(apply_h_epsilon(kPi / 2.0, 0.01)), 0.99, 1e-15);
  EXPECT_EQ(apply_h_epsilon(0.0, 0.0), 0.0);
}

}  // namespace
}  // namespace evocpg::qea

#include "cpg/feedback.hpp"

#include <gtest/gtest.h>

namespace evocpg::cpg {
namespace {

constexpr double kMass = 5.5;

FootPads even(double total) {
  return {total / 4, total / 4, total / 4, total / 4};
}

TEST(PostureSignals, VerticalIsZeroWhenThePadsCarryTheWeight) {
  const FsrReading fsr{even(0.3 * kMass * kGravity), even(0.7 * kMass * kGravity)};
  const PostureSignals s = posture_signals(fsr, kMass);
  EXPECT_NEAR(s.vertical, 0.0, 1e-12);
  EXPECT_NEAR(s.lateral, 0.0, 1e-12);
  EXPECT_NEAR(s.sagittal, 0.0, 1e-12);
}

TEST(PostureSignals, SignsFollowTheDefinitions) {
  FsrReading fsr{even(20.0), even(20.0)};
  fsr.left_foot.front_left += 3.0;  // load on the left edge and the front of the left foot
  const PostureSignals s = posture_signals(fsr, kMass);
  EXPECT_NEAR(s.vertical, 43.0 - kMass * kGravity, 1e-12);
  EXPECT_NEAR(s.lateral, 3.0, 1e-12);   // F_Ll - F_Lr
  EXPECT_NEAR(s.sagittal, 3.0, 1e-12);  // F_Lf - F_Lb

  FsrReading right{even(20.0), even(20.0)};
  right.right_foot.back_right += 2.0;
  const PostureSignals r = posture_signals(right, kMass);
  EXPECT_NEAR(r.lateral, -2.0, 1e-12);  // - F_Rr
  EXPECT_NEAR(r.sagittal, 2.0, 1e-12);  // - (F_Rf - F_Rb)
}

TEST(Feeds, PairsAreAntisymmetricAndTheVerticalTermFollowsTheSwing) {
  const FeedbackGains gains{.k1 = 1.0, .k2 = 10.0, .k3 = 100.0, .k4 = 1000.0, .k5 = 10000.0};
  const PostureSignals s{.vertical = 2.0, .lateral = 3.0, .sagittal = 5.0};
  const CpgFeeds up = feedback_feeds(s, gains, +0.5);
  const CpgFeeds down = feedback_feeds(s, gains, -0.5);
  EXPECT_DOUBLE_EQ(up[0], 1.0 * 2.0 + 10.0 * 3.0);        // eq 17, y1 - y2 > 0
  EXPECT_DOUBLE_EQ(down[0], -1.0 * 2.0 + 10.0 * 3.0);     // eq 17, y1 - y2 < 0
  EXPECT_DOUBLE_EQ(up[2], 100.0 * 5.0);                   // eq 19
  EXPECT_DOUBLE_EQ(down[2], up[2]);                       // no branch in eq 19
  EXPECT_DOUBLE_EQ(up[4], 1000.0 * 2.0 + 10000.0 * 3.0);  // eq 21
  EXPECT_DOUBLE_EQ(down[4], -1000.0 * 2.0 + 10000.0 * 3.0);
  for (const CpgFeeds& f : {up, down}) {
    EXPECT_EQ(f[1], -f[0]);  // eq 18
    EXPECT_EQ(f[3], -f[2]);  // eq 20
    EXPECT_EQ(f[5], -f[4]);  // eq 22
    EXPECT_EQ(f[6], 0.0);
    EXPECT_EQ(f[7], 0.0);
  }
}

}  // namespace
}  // namespace evocpg::cpg

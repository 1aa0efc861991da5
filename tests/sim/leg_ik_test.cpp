#include "sim/leg_ik.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

#include "core/eval/random.hpp"

namespace evocpg::sim {
namespace {

const RobotModel& hsr_ix() {
  static const RobotModel model =
      RobotModel::from_file(std::filesystem::path(EVOCPG_SOURCE_DIR) / "sim/models/hsr_ix.urdf");
  return model;
}

Eigen::Matrix3d rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

void expect_all_finite(const LegAngles& angles) {
  for (double angle : angles) EXPECT_TRUE(std::isfinite(angle));
}

TEST(LegKinematics, StraightLegAtZero) {
  for (Side side : kSides) {
    const LegChain& leg = hsr_ix().leg(side);
    const LegPose pose = leg_forward_kinematics(leg, LegAngles{});
    EXPECT_TRUE(pose.ankle.isApprox(leg.hip_in_pelvis - Eigen::Vector3d(0, 0, 0.25), 1e-15));
    EXPECT_TRUE(pose.foot_rotation.isIdentity(1e-15));
  }
}

TEST(LegKinematics, MatchesTheUrdfTreeKinematics) {
  const RobotModel& model = hsr_ix();
  Rng rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> positions(model.joints().size(), 0.0);
    for (Side side : kSides) {
      const LegChain& leg = model.leg(side);
      LegAngles angles{};
      for (std::size_t i = 0; i < angles.size(); ++i) {
        angles[i] = rng.uniform(leg.lower[i], leg.upper[i]);
        positions[static_cast<std::size_t>(leg.joints[i])] = angles[i];
      }
      const Eigen::Isometry3d foot =
          link_poses(model, positions)[static_cast<std::size_t>(model.foot(side).link)];
      const LegPose pose = leg_forward_kinematics(leg, angles);
      EXPECT_LT((pose.ankle - foot.translation()).norm(), 1e-14);
      EXPECT_LT((pose.foot_rotation - foot.linear()).norm(), 1e-14);
    }
  }
}

// Joint-space samples on the IK's branch (knee bent forwards, hip above the ankle in the
// ankle-pitch frame, |hip roll| < 90 deg) come back as the same angles and pose.
TEST(LegIk, RoundTripFromRandomJointAngles) {
  Rng rng(11);
  int tested = 0;
  for (Side side : kSides) {
    const LegChain& leg = hsr_ix().leg(side);
    while (tested < 20000) {
      LegAngles angles{};
      for (std::size_t i = 0; i < angles.size(); ++i) {
        angles[i] = rng.uniform(leg.lower[i], leg.upper[i]);
      }
      const double knee = angles[static_cast<std::size_t>(LegJoint::knee)];
      const double ankle_pitch = angles[static_cast<std::size_t>(LegJoint::ankle_pitch)];
      if (knee < 0.05 || knee + ankle_pitch > std::numbers::pi / 2) continue;
      ++tested;
      const LegPose target = leg_forward_kinematics(leg, angles);
      const LegIkSolution solution = solve_leg_ik(leg, target);
      ASSERT_TRUE(solution.exact());
      const LegPose reached = leg_forward_kinematics(leg, solution.angles);
      ASSERT_LT((reached.ankle - target.ankle).norm(), 1e-9);
      ASSERT_LT((reached.foot_rotation - target.foot_rotation).norm(), 1e-9);
      for (std::size_t i = 0; i < angles.size(); ++i) {
        ASSERT_NEAR(solution.angles[i], angles[i], 1e-8) << i;
      }
    }
    tested = 0;
  }
}

// Cartesian samples over the walking workspace: ankles up to 10 cm ahead, 5 cm behind and
// 5 cm beside the hip point, from the straight leg to deeply bent ones, foot turned and tilted.
TEST(LegIk, RoundTripOverTheWalkingWorkspace) {
  Rng rng(5);
  for (Side side : kSides) {
    const LegChain& leg = hsr_ix().leg(side);
    for (int trial = 0; trial < 20000; ++trial) {
      const Eigen::Vector3d offset(rng.uniform(-0.05, 0.10), rng.uniform(-0.05, 0.05),
                                   rng.uniform(-0.25, -0.19));
      if (offset.norm() > leg.thigh_length + leg.shank_length) continue;  // beyond the straight leg
      const bool flat = trial % 2 == 0;
      const Eigen::Matrix3d foot =
          flat ? rpy(0, 0, rng.uniform(-0.5, 0.5))
               : rpy(rng.uniform(-0.15, 0.15), rng.uniform(-0.15, 0.15), rng.uniform(-0.5, 0.5));
      const LegPose target{leg.hip_in_pelvis + offset, foot};
      const LegIkSolution solution = solve_leg_ik(leg, target);
      ASSERT_TRUE(solution.exact())
          << "offset " << offset.transpose() << " angles "
          << Eigen::Map<const Eigen::Matrix<double, 1, kLegJointCount>>(solution.angles.data());
      const LegPose reached = leg_forward_kinematics(leg, solution.angles);
      ASSERT_LT((reached.ankle - target.ankle).norm(), 1e-9);
      ASSERT_LT((reached.foot_rotation - target.foot_rotation).norm(), 1e-9);
    }
  }
}

TEST(LegIk, FlatFootHelperKeepsTheSoleLevel) {
  const LegChain& leg = hsr_ix().leg(Side::right);
  const Eigen::Vector3d ankle = leg.hip_in_pelvis + Eigen::Vector3d(0.03, 0.01, -0.22);
  const LegIkSolution solution = solve_leg_ik_flat_foot(leg, ankle, 0.2);
  ASSERT_TRUE(solution.exact());
  const LegPose reached = leg_forward_kinematics(leg, solution.angles);
  EXPECT_LT((reached.ankle - ankle).norm(), 1e-12);
  EXPECT_NEAR(reached.foot_rotation(2, 2), 1.0, 1e-12);
  EXPECT_NEAR(std::atan2(reached.foot_rotation(1, 0), reached.foot_rotation(0, 0)), 0.2, 1e-12);
}

TEST(LegIk, TooFarIsClampedToTheStraightLegOnTheSameRay) {
  const LegChain& leg = hsr_ix().leg(Side::left);
  const Eigen::Vector3d direction = Eigen::Vector3d(0.2, 0.1, -1.0).normalized();
  const LegIkSolution solution =
      solve_leg_ik_flat_foot(leg, leg.hip_in_pelvis + 0.4 * direction, 0.0);
  EXPECT_TRUE(solution.reach_clamped);
  expect_all_finite(solution.angles);
  EXPECT_NEAR(solution.angles[static_cast<std::size_t>(LegJoint::knee)], 0.0, 1e-6);
  const LegPose reached = leg_forward_kinematics(leg, solution.angles);
  EXPECT_LT((reached.ankle - (leg.hip_in_pelvis + 0.25 * direction)).norm(), 1e-9);
}

TEST(LegIk, TooCloseIsClampedToTheMostBentKnee) {
  const LegChain& leg = hsr_ix().leg(Side::left);
  const LegIkSolution solution =
      solve_leg_ik_flat_foot(leg, leg.hip_in_pelvis + Eigen::Vector3d(0, 0, -0.02), 0.0);
  EXPECT_TRUE(solution.reach_clamped);
  expect_all_finite(solution.angles);
  const double knee_max = leg.upper[static_cast<std::size_t>(LegJoint::knee)];
  EXPECT_NEAR(solution.angles[static_cast<std::size_t>(LegJoint::knee)], knee_max, 1e-9);
}

TEST(LegIk, DegenerateTargetsGiveFiniteAngles) {
  const LegChain& leg = hsr_ix().leg(Side::right);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& ankle :
       {leg.hip_in_pelvis, Eigen::Vector3d(nan, 0, -0.2), Eigen::Vector3d(0, inf, -0.2)}) {
    const LegIkSolution solution = solve_leg_ik_flat_foot(leg, ankle, 0.0);
    EXPECT_TRUE(solution.reach_clamped);
    expect_all_finite(solution.angles);
  }
  const LegIkSolution bad_yaw =
      solve_leg_ik_flat_foot(leg, leg.hip_in_pelvis + Eigen::Vector3d(0, 0, -0.2), nan);
  EXPECT_TRUE(bad_yaw.reach_clamped);
  expect_all_finite(bad_yaw.angles);
}

TEST(LegIk, JointLimitsAreEnforcedAndCounted) {
  const LegChain& leg = hsr_ix().leg(Side::left);
  // Hip yaw is limited to +-0.8 rad; a foot turned by 1.5 rad cannot be reached.
  const LegIkSolution solution =
      solve_leg_ik_flat_foot(leg, leg.hip_in_pelvis + Eigen::Vector3d(0, 0, -0.22), 1.5);
  EXPECT_FALSE(solution.reach_clamped);
  EXPECT_EQ(solution.joints_clamped, 1);
  EXPECT_DOUBLE_EQ(solution.angles[static_cast<std::size_t>(LegJoint::hip_yaw)], 0.8);
  for (std::size_t i = 0; i < solution.angles.size(); ++i) {
    EXPECT_GE(solution.angles[i], leg.lower[i]);
    EXPECT_LE(solution.angles[i], leg.upper[i]);
  }
}

TEST(WalkingReadyPose, FeetUnderTheHipsAtZc) {
  const RobotModel& model = hsr_ix();
  const std::vector<double> pose = walking_ready_pose(model, 0.2395);
  for (Side side : kSides) {
    const LegChain& leg = model.leg(side);
    LegAngles angles{};
    for (std::size_t i = 0; i < angles.size(); ++i) {
      angles[i] = pose[static_cast<std::size_t>(leg.joints[i])];
    }
    const LegPose reached = leg_forward_kinematics(leg, angles);
    EXPECT_NEAR(reached.ankle.z(), -0.2395, 1e-12);
    EXPECT_NEAR(reached.ankle.y(), leg.hip_in_pelvis.y(), 1e-12);
    EXPECT_NEAR(angles[static_cast<std::size_t>(LegJoint::knee)], 2 * std::acos(0.838), 1e-12);
  }
  EXPECT_THROW(walking_ready_pose(model, 0.30), std::invalid_argument);
}

}  // namespace
}  // namespace evocpg::sim

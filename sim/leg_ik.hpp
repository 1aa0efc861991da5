#pragma once

#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "sim/robot_model.hpp"

namespace evocpg::sim {

// Leg joint angles indexed by LegJoint (hip yaw, hip roll, hip pitch, knee, ankle pitch,
// ankle roll), in radians, signs as in the URDF (see sim/models/hsr_ix.urdf).
using LegAngles = std::array<double, kLegJointCount>;

// Ankle point and foot orientation, both relative to the pelvis frame.
struct LegPose {
  Eigen::Vector3d ankle = Eigen::Vector3d::Zero();
  Eigen::Matrix3d foot_rotation = Eigen::Matrix3d::Identity();
};

struct LegIkSolution {
  LegAngles angles{};
  // The ankle target lay outside the shell the leg can reach (farther than the straight leg
  // or closer than the most bent knee allows) and was moved radially onto it.
  bool reach_clamped = false;
  // How many angles had to be clamped to the URDF joint limits; each clamp moves the foot
  // away from the (reach-clamped) target.
  int joints_clamped = 0;

  bool exact() const { return !reach_clamped && joints_clamped == 0; }
};

// Forward kinematics of one leg from the same link lengths the IK uses.
LegPose leg_forward_kinematics(const LegChain& leg, const LegAngles& angles);

// Closed-form inverse kinematics (the hip yaw, roll and pitch axes meet in one point, the
// ankle pitch and roll axes in another). Never returns NaN: unreachable targets are clamped
// and reported in the solution.
LegIkSolution solve_leg_ik(const LegChain& leg, const LegPose& target);

// The walking case: the sole parallel to the pelvis's x-y plane, turned by `foot_yaw`.
LegIkSolution solve_leg_ik_flat_foot(const LegChain& leg, const Eigen::Vector3d& ankle,
                                     double foot_yaw);

// Joint positions (indexed by model joint) of the walking-ready pose: both feet flat with
// their ankle points straight below the hip points, `pelvis_to_ankle_height` below the pelvis
// centre; every other joint at zero. Throws std::invalid_argument if that height cannot be
// reached without clamping.
std::vector<double> walking_ready_pose(const RobotModel& model, double pelvis_to_ankle_height);

}  // namespace evocpg::sim

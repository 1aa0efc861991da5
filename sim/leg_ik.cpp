#include "sim/leg_ik.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace evocpg::sim {
namespace {

Eigen::Matrix3d rot_x(double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()).toRotationMatrix();
}
Eigen::Matrix3d rot_y(double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
}
Eigen::Matrix3d rot_z(double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

double angle_of(const LegAngles& angles, LegJoint joint) {
  return angles[static_cast<std::size_t>(joint)];
}

}  // namespace

LegPose leg_forward_kinematics(const LegChain& leg, const LegAngles& q) {
  const Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  const Eigen::Matrix3d hip = rot_z(angle_of(q, LegJoint::hip_yaw)) *
                              rot_x(angle_of(q, LegJoint::hip_roll)) *
                              rot_y(angle_of(q, LegJoint::hip_pitch));
  const Eigen::Matrix3d shank = hip * rot_y(angle_of(q, LegJoint::knee));
  LegPose pose;
  pose.ankle =
      leg.hip_in_pelvis + hip * (leg.thigh_length * down) + shank * (leg.shank_length * down);
  pose.foot_rotation =
      shank * rot_y(angle_of(q, LegJoint::ankle_pitch)) * rot_x(angle_of(q, LegJoint::ankle_roll));
  return pose;
}

LegIkSolution solve_leg_ik(const LegChain& leg, const LegPose& target) {
  const double thigh = leg.thigh_length;
  const double shank = leg.shank_length;
  LegIkSolution solution;

  // The hip-to-ankle distance does not depend on the orientation, so reach is a spherical
  // shell around the hip point: from the most bent knee the limits allow to the straight leg.
  const double knee_max =
      std::clamp(leg.upper[static_cast<std::size_t>(LegJoint::knee)], 0.0, std::numbers::pi);
  const double reach_min =
      std::sqrt(thigh * thigh + shank * shank + 2.0 * thigh * shank * std::cos(knee_max));
  const double reach_max = thigh + shank;

  Eigen::Vector3d hip_to_ankle = target.ankle - leg.hip_in_pelvis;
  const double distance = hip_to_ankle.norm();
  if (!(distance >= reach_min && distance <= reach_max)) {
    solution.reach_clamped = true;
    // With no direction to keep (target on the hip point or not finite) the nearest
    // reachable point is taken straight below the hip.
    const Eigen::Vector3d direction = (std::isfinite(distance) && distance > 1e-12)
                                          ? Eigen::Vector3d(hip_to_ankle / distance)
                                          : Eigen::Vector3d(-Eigen::Vector3d::UnitZ());
    hip_to_ankle = direction *
                   std::clamp(std::isfinite(distance) ? distance : reach_max, reach_min, reach_max);
  }
  Eigen::Matrix3d foot = target.foot_rotation;
  if (!foot.allFinite()) {
    solution.reach_clamped = true;
    foot = Eigen::Matrix3d::Identity();
  }

  // Ankle-to-hip vector in the foot frame: it fixes the ankle roll, the knee and the ankle
  // pitch independently of the three hip joints.
  const Eigen::Vector3d r = foot.transpose() * (-hip_to_ankle);
  const double c = r.squaredNorm();
  const double cos_knee =
      std::clamp((c - thigh * thigh - shank * shank) / (2.0 * thigh * shank), -1.0, 1.0);
  const double knee = std::acos(cos_knee);
  const double ankle_roll = std::atan2(r.y(), r.z());
  const double ankle_pitch = std::atan2(-r.x(), std::hypot(r.y(), r.z())) -
                             std::atan2(thigh * std::sin(knee), thigh * std::cos(knee) + shank);

  // The hip orientation Rz(yaw) Rx(roll) Ry(pitch) is what remains of the foot orientation.
  const Eigen::Matrix3d hip =
      foot * rot_x(ankle_roll).transpose() * rot_y(knee + ankle_pitch).transpose();
  const double hip_yaw = std::atan2(-hip(0, 1), hip(1, 1));
  const double hip_roll =
      std::atan2(hip(2, 1), -hip(0, 1) * std::sin(hip_yaw) + hip(1, 1) * std::cos(hip_yaw));
  const double hip_pitch = std::atan2(-hip(2, 0), hip(2, 2));

  solution.angles = {hip_yaw, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll};
  for (std::size_t i = 0; i < solution.angles.size(); ++i) {
    const double clamped = std::clamp(solution.angles[i], leg.lower[i], leg.upper[i]);
    if (clamped != solution.angles[i]) {
      solution.angles[i] = clamped;
      ++solution.joints_clamped;
    }
  }
  return solution;
}

LegIkSolution solve_leg_ik_flat_foot(const LegChain& leg, const Eigen::Vector3d& ankle,
                                     double foot_yaw) {
  return solve_leg_ik(leg, LegPose{ankle, rot_z(foot_yaw)});
}

std::vector<double> walking_ready_pose(const RobotModel& model, double pelvis_to_ankle_height) {
  std::vector<double> positions(model.joints().size(), 0.0);
  for (Side side : kSides) {
    const LegChain& leg = model.leg(side);
    const Eigen::Vector3d ankle(leg.hip_in_pelvis.x(), leg.hip_in_pelvis.y(),
                                -pelvis_to_ankle_height);
    const LegIkSolution solution = solve_leg_ik_flat_foot(leg, ankle, 0.0);
    if (!solution.exact()) {
      throw std::invalid_argument("walking_ready_pose: pelvis-to-ankle height " +
                                  std::to_string(pelvis_to_ankle_height) +
                                  " m is out of the legs' reach");
    }
    for (int i = 0; i < kLegJointCount; ++i) {
      positions[static_cast<std::size_t>(leg.joints[static_cast<std::size_t>(i)])] =
          solution.angles[static_cast<std::size_t>(i)];
    }
  }
  return positions;
}

}  // namespace evocpg::sim

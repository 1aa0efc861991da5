#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/robot_model.hpp"
#include "sim/world.hpp"

namespace evocpg::sim {

// The MJCF document of the robot that MuJoCo compiles: the RobotModel's links as bodies (body
// frame = URDF link frame, so link poses need no conversion), its moving joints as hinges and
// slides under a free base, one velocity actuator per driven joint, and the ground plane. It is
// built from the RobotModel, not from the URDF file, so both engines see the same parsed robot:
// the same inertias, joint limits, frozen joints and collision shapes. Only the FSR pads (and,
// with settings.body_contact, the other links) collide, and only with the ground.
//
// Names: bodies are the model's link names, joints and actuators the model's joint names, and
// pad geoms "<foot link>/<pad collision name>" (see mujoco_pad_geom_name).
std::string mujoco_model_xml(const RobotModel& model, const WorldSettings& settings,
                             const std::vector<std::optional<double>>& locked_angles);

std::string mujoco_pad_geom_name(const RobotModel& model, Side side, int pad);

// The gain kv of a joint's servo, kv (commanded velocity - qdot) within the joint's effort.
double mujoco_servo_damping(const MujocoSettings& settings, const Joint& joint);

// The servo's damping term -kv qdot must be integrated implicitly to stay stable on the light
// links at 1 kHz. The implicit integrator does so for an actuator's velocity gain; Euler only
// for joint damping. So with Euler (true here) the -kv qdot term is the joint's damping and
// the actuator a torque motor, which the World sets so that their sum stays within the
// effort; otherwise the actuator is a velocity servo.
bool mujoco_servo_damping_on_joint(const MujocoSettings& settings);

}  // namespace evocpg::sim

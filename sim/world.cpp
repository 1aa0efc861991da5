#include "sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/engines.hpp"

namespace evocpg::sim {

std::unique_ptr<World> make_world(std::shared_ptr<const RobotModel> model,
                                  const WorldSettings& settings, const InitialState& initial) {
  if (!model) throw std::invalid_argument("World: no robot model");
  if (initial.joint_positions.size() != model->joints().size()) {
    throw std::invalid_argument("World: one initial position per joint expected");
  }
  if (!(settings.time_step > 0.0)) {
    throw std::invalid_argument("World: the time step must be positive");
  }
  switch (settings.engine) {
    case Engine::bullet:
      return make_bullet_world(std::move(model), settings, initial);
    case Engine::mujoco:
      return make_mujoco_world(std::move(model), settings, initial);
  }
  throw std::invalid_argument("World: unknown engine");
}

// How far the ground under the robot rises above z = 0 on a slope: the plane's height at the
// pelvis, plus what it gains over 10 cm (the feet reach about 5 cm ahead of and behind the
// pelvis), so no pad starts inside the ground. The robot settles onto it within the first
// few milliseconds.
static double sloped_ground_lift(const WorldSettings& settings, const InitialState& initial) {
  const double rise = std::tan(settings.ground_slope);
  const double direction = settings.ground_slope_direction;
  const double along =
      initial.base_xy.x() * std::cos(direction) + initial.base_xy.y() * std::sin(direction);
  return along * rise + 0.1 * std::fabs(rise);
}

Eigen::Isometry3d initial_pelvis_pose(const RobotModel& model, const WorldSettings& settings,
                                      const InitialState& initial) {
  const std::vector<Eigen::Isometry3d> poses = link_poses(model, initial.joint_positions);
  const double lowest = collision_vertical_extent(model, poses).lowest;
  Eigen::Isometry3d pelvis = Eigen::Isometry3d::Identity();
  pelvis.translation() =
      Eigen::Vector3d(initial.base_xy.x(), initial.base_xy.y(),
                      initial.ground_clearance - lowest + sloped_ground_lift(settings, initial));
  pelvis.linear() =
      Eigen::AngleAxisd(initial.base_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return pelvis;
}

Eigen::Vector3d ground_normal(const WorldSettings& settings) {
  const double slope = settings.ground_slope;
  const double direction = settings.ground_slope_direction;
  return {-std::sin(slope) * std::cos(direction), -std::sin(slope) * std::sin(direction),
          std::cos(slope)};
}

namespace {

// One step of the FSR's first-order low-pass: filtered += dt / (tau + dt) * (raw - filtered).
void low_pass_pad_forces(const PadForces& raw, double time_constant, double dt,
                         PadForces& filtered) {
  const double blend = time_constant > 0.0 ? dt / (time_constant + dt) : 1.0;
  for (std::size_t s = 0; s < 2; ++s) {
    for (std::size_t pad = 0; pad < kPadCount; ++pad) {
      filtered[s][pad] += blend * (raw[s][pad] - filtered[s][pad]);
    }
  }
}

// The frozen joints' angles, from the initial pose; a frozen fixed joint stays as it is.
std::vector<std::optional<double>> locked_joint_angles(const RobotModel& model,
                                                       const std::vector<int>& frozen_joints,
                                                       const InitialState& initial) {
  std::vector<std::optional<double>> locked(static_cast<std::size_t>(model.joint_count()));
  for (int joint : frozen_joints) {
    if (joint < 0 || joint >= model.joint_count()) throw std::out_of_range("frozen joint index");
    if (model.joint(joint).movable()) {
      locked[static_cast<std::size_t>(joint)] =
          initial.joint_positions[static_cast<std::size_t>(joint)];
    }
  }
  return locked;
}

}  // namespace

World::World(std::shared_ptr<const RobotModel> model, const WorldSettings& settings,
             const InitialState& initial)
    : model_(std::move(model)),
      settings_(settings),
      locked_angles_(locked_joint_angles(*model_, settings_.frozen_joints, initial)) {}

bool World::driven(int joint) const {
  return model().joint(joint).movable() && !locked_angles_.at(static_cast<std::size_t>(joint));
}

void World::set_joint_target(int joint, double position) {
  const Joint& model_joint = model().joint(joint);
  if (!std::isfinite(position)) {
    throw std::invalid_argument("joint '" + model_joint.name + "': target is not finite");
  }
  if (!driven(joint)) return;
  // A target beyond a limit would only make the servo push against the limit.
  set_servo_target(joint, std::clamp(position, model_joint.lower, model_joint.upper));
}

void World::set_joint_targets(std::span<const double> positions) {
  if (positions.size() != model().joints().size()) {
    throw std::invalid_argument("set_joint_targets: one target per joint expected");
  }
  for (std::size_t j = 0; j < positions.size(); ++j) {
    set_joint_target(static_cast<int>(j), positions[j]);
  }
}

void World::step() {
  for (auto& foot : pad_forces_) foot.fill(0.0);
  step_engine(pad_forces_);
  ++steps_;
  low_pass_pad_forces(pad_forces_, settings_.fsr_filter_time_constant, settings_.time_step,
                      filtered_pad_forces_);
}

double World::time() const {
  return static_cast<double>(steps_) * settings_.time_step;
}

double World::joint_position(int joint) const {
  if (const std::optional<double>& locked = locked_angles_.at(static_cast<std::size_t>(joint))) {
    return *locked;
  }
  return model().joint(joint).movable() ? driven_joint_position(joint) : 0.0;
}

double World::joint_velocity(int joint) const {
  return driven(joint) ? driven_joint_velocity(joint) : 0.0;
}

std::vector<double> World::joint_positions() const {
  std::vector<double> positions(model().joints().size());
  for (std::size_t j = 0; j < positions.size(); ++j) {
    positions[j] = joint_position(static_cast<int>(j));
  }
  return positions;
}

std::optional<std::string> World::divergence() const {
  const DivergenceLimits& limits = settings().divergence;
  if (std::optional<std::string> reason = engine_divergence()) return reason;
  const BaseState base = base_state();
  std::ostringstream reason;
  if (!base.position.allFinite() || !base.orientation.coeffs().allFinite() ||
      !base.linear_velocity.allFinite() || !base.angular_velocity.allFinite()) {
    return "base state is not finite";
  }
  if (base.linear_velocity.norm() > limits.max_base_speed) {
    reason << "base speed " << base.linear_velocity.norm() << " m/s exceeds "
           << limits.max_base_speed;
    return reason.str();
  }
  if (base.angular_velocity.norm() > limits.max_base_angular_speed) {
    reason << "base angular speed " << base.angular_velocity.norm() << " rad/s exceeds "
           << limits.max_base_angular_speed;
    return reason.str();
  }
  if (base.position.norm() > limits.max_distance) {
    reason << "base is " << base.position.norm() << " m from the origin";
    return reason.str();
  }
  if (base.position.z() < limits.min_base_height) {
    reason << "base height " << base.position.z() << " m is below the ground";
    return reason.str();
  }
  for (int j = 0; j < model().joint_count(); ++j) {
    const double position = joint_position(j);
    const double velocity = joint_velocity(j);
    const std::string& name = model().joint(j).name;
    if (!std::isfinite(position) || !std::isfinite(velocity)) {
      return "joint '" + name + "' state is not finite";
    }
    if (std::abs(velocity) > limits.max_joint_speed) {
      reason << "joint '" << name << "' speed " << std::abs(velocity) << " exceeds "
             << limits.max_joint_speed;
      return reason.str();
    }
  }
  return std::nullopt;
}

}  // namespace evocpg::sim

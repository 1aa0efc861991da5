#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sim/bullet_settings.hpp"
#include "sim/mujoco_settings.hpp"
#include "sim/robot_model.hpp"

namespace evocpg::sim {

// Which physics engine rolls a walk out. Bullet is the engine the project is validated on;
// MuJoCo steps the same robot about ten times cheaper with its own contact and servo models.
enum class Engine { bullet, mujoco };

// btMultiBodyJointMotor is an implicit velocity servo: each step it asks for the joint
// velocity  bandwidth * (q_target - q) + velocity_gain * (qdot_target - qdot) + qdot,
// clamped to the URDF velocity limit, reached with at most effort * dt impulse. Being
// implicit it stays stable on the light ankle and wrist links where an explicit PD at 1 kHz
// diverges.
struct ServoGains {
  double bandwidth = 50.0;     // 1/s: position error closed with time constant 1 / bandwidth
  double velocity_gain = 1.0;  // 1 damps all velocity not asked for by the position error
};

// Beyond these limits the state is treated as diverged even if it is still finite.
struct DivergenceLimits {
  double max_base_speed = 20.0;         // m/s
  double max_base_angular_speed = 100;  // rad/s
  double max_joint_speed = 200.0;       // rad/s or m/s
  double max_distance = 100.0;          // m from the origin
  double min_base_height = -1.0;        // m: below this it fell through the ground
};

// What a world is, whichever engine steps it; what only one engine reads is in its own
// settings, `bullet` and `mujoco`, which the other engine ignores.
struct WorldSettings {
  Engine engine = Engine::bullet;
  // 1 kHz: slower rates need far more iterations to keep the feet from sliding and sinking,
  // which costs more than the steps saved.
  double time_step = 1e-3;  // s
  double gravity = 9.81;    // m/s^2, along -z
  BulletSettings bullet;
  MujocoSettings mujoco;
  ServoGains leg_servo{50.0, 1.0};
  ServoGains upper_body_servo{20.0, 1.0};  // RC servos are softer than harmonic drives
  double ground_friction = 1.0;            // Coulomb coefficient between any link and the ground
  // rad: the ground plane rises by this angle along ground_slope_direction (positive, with
  // the default direction: walking uphill). The robot is placed high enough that no pad starts
  // inside the slope.
  double ground_slope = 0.0;
  // rad: the direction the ground rises towards, from +x towards +y (0: straight ahead,
  // pi/2: to the robot's left), so a trial can meet a slope from any side.
  double ground_slope_direction = 0.0;
  // Time constant of the first-order low-pass behind filtered_pad_forces(), like the RC
  // filter of a real FSR's electronics: per-step contact forces chatter between pads and
  // between feet, which makes raw "both feet loaded" tests unreliable. 0 disables the filter.
  double fsr_filter_time_constant = 0.01;  // s
  // Model joint indices built as rigid joints, locked at their initial position: a joint the
  // controller never moves costs solver rows (motor and limit) and buys nothing.
  std::vector<int> frozen_joints;
  // false: only the feet collide with the ground; the other links pass through it. A walk
  // is meant to touch the ground with its FSR pads alone and ends as a fall when the pelvis
  // drops or tilts, so what a fallen body rests on does not matter to it, while the pairs of
  // links near the ground (the ankle housings in a tilted stance) cost contact work on every
  // step of it.
  bool body_contact = true;  // the earlier results' contact; the walk's config (false) is cheaper
  DivergenceLimits divergence;
};

struct InitialState {
  std::vector<double> joint_positions;  // indexed by model joint; entries of fixed joints ignored
  Eigen::Vector2d base_xy = Eigen::Vector2d::Zero();  // pelvis centre over the ground, m
  double base_yaw = 0.0;                              // rad
  // The pelvis is placed so that the lowest collision shape floats this far above the ground.
  double ground_clearance = 1e-4;  // m
};

struct BaseState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // pelvis centre, world frame
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  double roll = 0.0;   // rad, about x, from getEulerZYX of the pelvis frame
  double pitch = 0.0;  // rad, about y
  double yaw = 0.0;    // rad, about z
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();   // of the pelvis COM, world
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // world frame
};

// Normal ground-reaction force on each FSR pad, N, indexed [Side][Pad].
using PadForces = std::array<std::array<double, kPadCount>, 2>;

// One rollout's physics: the robot on a ground plane, stepped by one engine. A World is built
// fresh for every rollout, as Bullet is only bit-reproducible from a fresh world (restoring a
// used one keeps solver caches and pair orderings). Single-threaded; a World must not be
// shared between threads, different Worlds may run concurrently. Everything is in model
// indices (links, joints, pads), whatever the engine builds internally.
class World {
 public:
  virtual ~World() = default;
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  World(World&&) = delete;
  World& operator=(World&&) = delete;

  const RobotModel& model() const { return *model_; }
  const WorldSettings& settings() const { return settings_; }

  // Position targets for the joint servos; fixed and frozen joints ignore theirs. A target
  // beyond a joint limit is clamped to it; a non-finite one throws std::invalid_argument.
  void set_joint_target(int joint, double position);
  void set_joint_targets(std::span<const double> positions);  // one per model joint

  // Advances by exactly one physics step of settings().time_step.
  void step();
  // A force (N, world frame) on the pelvis's centre of mass during the next step only: a push.
  virtual void push_base(const Eigen::Vector3d& force) = 0;
  std::int64_t step_count() const { return steps_; }
  double time() const;

  virtual BaseState base_state() const = 0;
  // Pose of a link frame (the URDF link frame, not the engine's COM frame) in the world.
  virtual Eigen::Isometry3d link_pose(int link) const = 0;
  double joint_position(int joint) const;  // frozen joints: their locked position
  double joint_velocity(int joint) const;
  std::vector<double> joint_positions() const;
  // Pad forces of the last step (all zero before the first).
  const PadForces& pad_forces() const { return pad_forces_; }
  // The same through the FSR low-pass (settings().fsr_filter_time_constant), starting at 0.
  const PadForces& filtered_pad_forces() const { return filtered_pad_forces_; }

  // Why the state is no longer physical (non-finite, beyond settings().divergence, or
  // refused by the engine), or nullopt while it is fine.
  std::optional<std::string> divergence() const;

 protected:
  // Takes the arguments make_world() checked. Throws std::out_of_range on a frozen joint
  // index the model does not have.
  World(std::shared_ptr<const RobotModel> model, const WorldSettings& settings,
        const InitialState& initial);

  // Per model joint: the angle a frozen joint is locked at, nullopt for every other joint.
  const std::vector<std::optional<double>>& locked_angles() const { return locked_angles_; }
  // Whether the engine moves and drives a joint: it is movable and not frozen.
  bool driven(int joint) const;

  // What each engine does its own way, for driven joints only (see driven()): the servo's
  // target, already within the joint's limits, and the joint's state.
  virtual void set_servo_target(int joint, double target) = 0;
  virtual double driven_joint_position(int joint) const = 0;
  virtual double driven_joint_velocity(int joint) const = 0;
  // One physics step, adding the normal force of the step's contacts on each pad to `pads`
  // (which arrives zeroed).
  virtual void step_engine(PadForces& pads) = 0;
  // What the engine itself found wrong with the last step, checked before the limits.
  virtual std::optional<std::string> engine_divergence() const { return std::nullopt; }

 private:
  std::shared_ptr<const RobotModel> model_;
  WorldSettings settings_;
  std::vector<std::optional<double>> locked_angles_;
  PadForces pad_forces_{};
  PadForces filtered_pad_forces_{};
  std::int64_t steps_ = 0;
};

// Which servo gains drive a joint: the legs' (harmonic drives) or the upper body's.
inline const ServoGains& servo_gains(const WorldSettings& settings, const Joint& joint) {
  return joint.group == JointGroup::leg ? settings.leg_servo : settings.upper_body_servo;
}

// Builds the world of settings.engine. Throws std::invalid_argument on settings no engine can
// build (no model, a wrong number of initial positions, a non-positive step) and
// std::runtime_error when the engine refuses the model.
std::unique_ptr<World> make_world(std::shared_ptr<const RobotModel> model,
                                  const WorldSettings& settings, const InitialState& initial);

// Where the pelvis starts: over initial.base_xy, turned by base_yaw, high enough that the
// lowest collision shape floats initial.ground_clearance above the (possibly sloped) ground.
Eigen::Isometry3d initial_pelvis_pose(const RobotModel& model, const WorldSettings& settings,
                                      const InitialState& initial);

// The unit normal of the ground plane through the origin (+z on flat ground).
Eigen::Vector3d ground_normal(const WorldSettings& settings);

}  // namespace evocpg::sim

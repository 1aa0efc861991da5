#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sim/robot_model.hpp"

namespace evocpg::sim {

// Which physics engine rolls a walk out. Bullet is the engine the project is validated on;
// MuJoCo steps the same robot about ten times cheaper with its own contact and servo models.
enum class Engine { bullet, mujoco };

struct SolverSettings {
  // 1 kHz: slower rates need far more iterations to keep the feet from sliding and sinking,
  // which costs more than the steps saved.
  double time_step = 1e-3;  // s
  // The sequential-impulse sweep count dominates the cost of a step; 20 holds the pose and
  // the contact forces (see benchmarks/bench_physics.cpp for what 10 and 50 give).
  int iterations = 20;
  double contact_erp = 0.2;           // fraction of a rigid contact's penetration removed per step
  double friction_erp = 0.2;          // same for the friction anchors
  double joint_erp = 0.2;             // same for joint-limit violations
  double linear_slop = 1e-5;          // m of penetration tolerated before it is corrected
  double warmstarting_factor = 0.85;  // share of last step's impulses the solver starts from
  double gravity = 9.81;              // m/s^2, along -z
  // Start the multibody rows (motors, limits, multibody contacts) from last step's impulses
  // too, not only the rigid-body rows: a walk is a slow motion, so last step's answer is most
  // of this one's and the solver needs fewer iterations to converge.
  bool articulated_warmstarting = false;
  // Bullet's default couples the two friction directions of a contact into one cone row per
  // iteration (with an atan2 and a sincos each); false solves them as two independent
  // box-limited rows, which costs less and leaves the walk's pad forces unchanged.
  bool implicit_cone_friction = true;
};

// btMultiBodyJointMotor is an implicit velocity servo: each step it asks for the joint
// velocity  bandwidth * (q_target - q) + velocity_gain * (qdot_target - qdot) + qdot,
// clamped to the URDF velocity limit, reached with at most effort * dt impulse. Being
// implicit it stays stable on the light ankle and wrist links where an explicit PD at 1 kHz
// diverges.
struct ServoGains {
  double bandwidth = 50.0;     // 1/s: position error closed with time constant 1 / bandwidth
  double velocity_gain = 1.0;  // 1 damps all velocity not asked for by the position error
};

// Soft contact for the FSR pads: rigid pads are statically indeterminate (the load jumps
// between diagonal pads), a damped spring under each pad spreads it the way the foam of a
// real sensor does. Heavy damping matters: lightly damped soft feet make the robot rock.
struct SoftContact {
  double stiffness = 3e4;  // N/m per contact point
  double damping = 1e3;    // N s/m per contact point
};

// Beyond these limits the state is treated as diverged even if it is still finite.
struct DivergenceLimits {
  double max_base_speed = 20.0;         // m/s
  double max_base_angular_speed = 100;  // rad/s
  double max_joint_speed = 200.0;       // rad/s or m/s
  double max_distance = 100.0;          // m from the origin
  double min_base_height = -1.0;        // m: below this it fell through the ground
};

// What only the MuJoCo engine reads (see experiments/README.md, "Two engines", for the
// experiments behind each default). SolverSettings::time_step and gravity, the servo
// bandwidths, the friction, the slope and the FSR filter are shared with Bullet.
struct MujocoSettings {
  enum class Integrator { euler, implicit };
  // Euler: semi-implicit, with joint damping (which carries the servos' damping, see
  // mujoco_model.hpp) integrated implicitly; twice as fast here as the implicit integrator,
  // which also differentiates the Coriolis forces.
  Integrator integrator = Integrator::euler;
  enum class Solver { newton, cg, pgs };
  Solver solver = Solver::newton;
  bool elliptic_cone = false;  // false: MuJoCo's default pyramidal friction cone
  int condim = 3;              // 1: frictionless, 3: sliding friction, 4: + torsional, 6: + rolling
  double impratio = 1.0;       // frictional-to-normal impedance ratio
  int iterations = 50;         // Newton solver iterations per step (stops early at tolerance)
  double tolerance = 1e-8;     // solver's relative cost improvement at which it stops
  // solref of the pad contacts: the time constant (s) and damping ratio of the spring-damper
  // the constraint relaxes along, and solimp (d0, dwidth, width in m) of its impedance.
  double contact_time_constant = 0.003;
  double contact_damping_ratio = 1.0;
  std::array<double, 3> contact_impedance{0.9, 0.95, 0.001};
  // N m s/rad (N s/m on a slider) of the velocity servo that realises a joint's commanded
  // velocity (see ServoGains): the stiffer, the closer to Bullet's motor, which reaches the
  // commanded velocity within one step unless the effort limit stops it.
  double leg_servo_damping = 50.0;
  double upper_body_servo_damping = 2.0;
  // kg m^2 of rotor inertia added to every driven joint: a geared servo's rotor, seen through
  // its gearbox (N^2 J: 5e-3 for a 1e-6 kg m^2 rotor behind 70:1). Without it the light
  // ankle and wrist links cannot take a stiff servo (the robot shakes and falls at kv >= 10).
  double armature = 0.005;
};

struct WorldSettings {
  Engine engine = Engine::bullet;
  SolverSettings solver;
  MujocoSettings mujoco;
  ServoGains leg_servo{50.0, 1.0};
  ServoGains upper_body_servo{20.0, 1.0};  // RC servos are softer than harmonic drives
  std::optional<SoftContact> foot_contact = SoftContact{};  // nullopt: rigid pads
  double ground_friction = 1.0;  // Coulomb coefficient between any link and the ground
  // rad: the ground plane rises by this angle along ground_slope_direction (positive, with
  // the default direction: walking uphill). The
  // robot is placed high enough that no pad starts inside the slope.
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
  // Build the links behind frozen and fixed joints as part of their parent's body (summed
  // mass, parallel-axis inertia, one compound collider): a rigid joint costs the solver as
  // much per pass over the links as a moving one. Link poses and joint readings stay those of
  // the model's links and joints.
  bool merge_rigid_links = false;
  // false: only the feet collide with the ground; the other links pass through it. A walk
  // is meant to touch the ground with its FSR pads alone and ends as a fall when the pelvis
  // drops or tilts, so what a fallen body rests on does not matter to it, while the pairs of
  // links near the ground (the ankle housings in a tilted stance) cost contact work on every
  // step of it.
  bool body_contact = true;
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
  World() = default;
  virtual ~World() = default;
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  World(World&&) = delete;
  World& operator=(World&&) = delete;

  virtual const RobotModel& model() const = 0;
  virtual const WorldSettings& settings() const = 0;

  // Position targets for the joint servos; fixed and frozen joints ignore theirs. A target
  // beyond a joint limit is clamped to it; a non-finite one throws std::invalid_argument.
  virtual void set_joint_target(int joint, double position) = 0;
  void set_joint_targets(std::span<const double> positions);  // one per model joint

  // Advances by exactly one physics step of settings().solver.time_step.
  virtual void step() = 0;
  // A force (N, world frame) on the pelvis's centre of mass during the next step only: a push.
  virtual void push_base(const Eigen::Vector3d& force) = 0;
  virtual std::int64_t step_count() const = 0;
  double time() const;

  virtual BaseState base_state() const = 0;
  // Pose of a link frame (the URDF link frame, not the engine's COM frame) in the world.
  virtual Eigen::Isometry3d link_pose(int link) const = 0;
  virtual double joint_position(int joint) const = 0;  // frozen joints: their locked position
  virtual double joint_velocity(int joint) const = 0;
  std::vector<double> joint_positions() const;
  // Pad forces of the last step (all zero before the first).
  virtual const PadForces& pad_forces() const = 0;
  // The same through the FSR low-pass (settings().fsr_filter_time_constant), starting at 0.
  virtual const PadForces& filtered_pad_forces() const = 0;

  // Why the state is no longer physical (non-finite, beyond settings().divergence, or
  // refused by the engine), or nullopt while it is fine.
  std::optional<std::string> divergence() const;

 protected:
  // What the engine itself found wrong with the last step, checked before the limits.
  virtual std::optional<std::string> engine_divergence() const { return std::nullopt; }
};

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

// One step of the FSR's first-order low-pass: filtered += dt / (tau + dt) * (raw - filtered).
void low_pass_pad_forces(const PadForces& raw, double time_constant, double dt,
                         PadForces& filtered);

}  // namespace evocpg::sim

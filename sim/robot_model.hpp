#pragma once

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace evocpg::sim {

// Supported subset of URDF. Floating and planar joints, meshes and mimic joints are rejected
// at load time rather than silently approximated.
enum class JointType { revolute, continuous, prismatic, fixed };
std::string_view to_string(JointType type);

// Which servo family drives a joint: the legs have stiff harmonic-drive DC motors, the upper
// body soft RC servos, so the simulation gives them different gains.
enum class JointGroup { leg, upper_body };

struct Box {
  Eigen::Vector3d size;  // full edge lengths along x, y, z
};
struct Cylinder {
  double radius = 0.0;
  double length = 0.0;  // along the z axis of its frame, as in URDF
};
struct Sphere {
  double radius = 0.0;
};
using Geometry = std::variant<Box, Cylinder, Sphere>;

struct CollisionShape {
  std::string name;  // the optional name attribute of <collision>; may be empty
  Geometry geometry;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
};

struct Inertial {
  double mass = 0.0;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // centre of mass frame, link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the COM, in the axes of `origin`
};

struct Link {
  std::string name;
  Inertial inertial;
  std::vector<CollisionShape> collisions;  // in file order
  int parent_joint = -1;                   // -1 for the root link
  std::vector<int> child_joints;
};

struct Joint {
  std::string name;
  JointType type = JointType::fixed;
  JointGroup group = JointGroup::upper_body;
  int parent_link = -1;
  int child_link = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // joint frame in the parent frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();           // unit vector in the joint frame
  double lower = 0.0;                                        // rad or m; -inf for continuous joints
  double upper = 0.0;                                        // rad or m; +inf for continuous joints
  double effort = 0.0;                                       // N m or N
  double velocity = 0.0;                                     // rad/s or m/s

  bool movable() const { return type != JointType::fixed; }
  bool has_limits() const { return type == JointType::revolute || type == JointType::prismatic; }
};

enum class Side { left = 0, right = 1 };
inline constexpr std::array<Side, 2> kSides = {Side::left, Side::right};

// Leg joints in kinematic order from the pelvis. In the URDF they are named
// "<p>_hip_yaw", "<p>_hip_roll", "<p>_hip_pitch", "<p>_knee", "<p>_ankle_pitch",
// "<p>_ankle_roll" with <p> = "l" or "r"; the child of "<p>_ankle_roll" is the foot link.
enum class LegJoint { hip_yaw = 0, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll };
inline constexpr int kLegJointCount = 6;
std::string_view leg_joint_suffix(LegJoint joint);  // "hip_yaw", ...

// The four force sensing resistors under each sole, in the order the readings are reported.
// "left" is +y of the foot frame on both feet.
enum class Pad { front_left = 0, front_right, back_left, back_right };
inline constexpr int kPadCount = 4;
inline constexpr std::array<std::string_view, kPadCount> kPadCollisionNames = {
    "fsr_front_left", "fsr_front_right", "fsr_back_left", "fsr_back_right"};

struct FsrPad {
  int collision_index = -1;                          // index into the foot link's collisions
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // in the foot frame
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
};

struct Foot {
  int link = -1;
  std::array<FsrPad, kPadCount> pads;  // indexed by Pad
};

// What analytic leg kinematics needs. The loader checks that the URDF has this structure:
// hip yaw (z), roll (x) and pitch (y) axes meeting in one hip point, the knee (y) straight
// below it, the ankle pitch (y) and roll (x) axes meeting in one ankle point straight below
// the knee, all joint frames parallel to the pelvis frame at the zero pose.
struct LegChain {
  std::array<int, kLegJointCount> joints{};  // model joint indices, indexed by LegJoint
  Eigen::Vector3d hip_in_pelvis = Eigen::Vector3d::Zero();  // the hip point, pelvis frame
  double thigh_length = 0.0;                                // hip point to knee axis
  double shank_length = 0.0;                                // knee axis to ankle point
  double ankle_to_sole = 0.0;  // ankle point down to the bottom of the FSR pads
  std::array<double, kLegJointCount> lower{};
  std::array<double, kLegJointCount> upper{};
};

// How a model is wrong about the robot it describes, for robustness scenarios: each link's
// mass scaled by its factor (its inertia with it, as if of the same shape and a denser or
// lighter material), and every joint's effort limit by one factor.
struct ModelError {
  std::vector<double> link_mass_scale;  // one per link; empty: all 1
  double effort_scale = 1.0;
};

// An immutable description of the robot, parsed once and shared by every rollout.
// Links are stored depth-first from the root (the pelvis), so a parent always precedes its
// children; joint j is the parent joint of link j + 1.
class RobotModel {
 public:
  // Both throw std::runtime_error naming the offending element, e.g.
  // "link 'x': mesh geometry is not supported".
  static RobotModel from_file(const std::filesystem::path& path);
  static RobotModel from_string(const std::string& urdf_xml);

  const std::string& name() const { return name_; }
  const std::vector<Link>& links() const { return links_; }
  const std::vector<Joint>& joints() const { return joints_; }
  const Link& link(int index) const { return links_.at(static_cast<std::size_t>(index)); }
  const Joint& joint(int index) const { return joints_.at(static_cast<std::size_t>(index)); }
  int link_count() const { return static_cast<int>(links_.size()); }
  int joint_count() const { return static_cast<int>(joints_.size()); }
  std::optional<int> find_link(std::string_view name) const;
  std::optional<int> find_joint(std::string_view name) const;
  int joint_index(std::string_view name) const;  // throws std::out_of_range

  double total_mass() const { return total_mass_; }
  // This model with `error` applied. Throws std::invalid_argument for a scale that is not
  // positive and finite, or a list of scales of another length than the links.
  RobotModel with_error(const ModelError& error) const;
  const LegChain& leg(Side side) const { return legs_[static_cast<std::size_t>(side)]; }
  const Foot& foot(Side side) const { return feet_[static_cast<std::size_t>(side)]; }

 private:
  RobotModel() = default;

  std::string name_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  double total_mass_ = 0.0;
  std::array<LegChain, 2> legs_;
  std::array<Foot, 2> feet_;

  friend class RobotModelBuilder;
};

// The motion a joint at `position` (rad or m) adds between its frame and its child link's:
// a rotation about the axis, a translation along it, none for a fixed joint.
Eigen::Isometry3d joint_motion(const Joint& joint, double position);

// Pose of every link frame relative to the root link frame, for joint positions indexed by
// joint (entries of fixed joints are ignored).
std::vector<Eigen::Isometry3d> link_poses(const RobotModel& model,
                                          std::span<const double> joint_positions);

struct VerticalExtent {
  double lowest = 0.0;
  double highest = 0.0;
};
// Exact vertical extent of all collision shapes for the given link poses (in any frame whose
// z axis is "up").
VerticalExtent collision_vertical_extent(const RobotModel& model,
                                         std::span<const Eigen::Isometry3d> link_poses);

}  // namespace evocpg::sim

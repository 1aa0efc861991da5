#include "sim/robot_model.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace evocpg::sim {

std::string_view to_string(JointType type) {
  switch (type) {
    case JointType::revolute:
      return "revolute";
    case JointType::continuous:
      return "continuous";
    case JointType::prismatic:
      return "prismatic";
    case JointType::fixed:
      return "fixed";
  }
  return "unknown";
}

std::string_view leg_joint_suffix(LegJoint joint) {
  switch (joint) {
    case LegJoint::hip_yaw:
      return "hip_yaw";
    case LegJoint::hip_roll:
      return "hip_roll";
    case LegJoint::hip_pitch:
      return "hip_pitch";
    case LegJoint::knee:
      return "knee";
    case LegJoint::ankle_pitch:
      return "ankle_pitch";
    case LegJoint::ankle_roll:
      return "ankle_roll";
  }
  return "unknown";
}

namespace {

[[noreturn]] void fail(std::string_view kind, std::string_view name, std::string_view what) {
  std::string message;
  message.append(kind).append(" '").append(name).append("': ").append(what);
  throw std::runtime_error(message);
}

std::string format_vector(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << '(' << v.x() << ", " << v.y() << ", " << v.z() << ')';
  return out.str();
}

// urdfdom reports why a document is malformed only through console_bridge, so the messages
// are captured for the duration of one parse and put into the exception. console_bridge's
// handler is process-global, hence the lock.
class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      if (!errors_.empty()) errors_ += "; ";
      errors_ += text;
    }
  }
  const std::string& errors() const { return errors_; }

 private:
  std::string errors_;
};

// urdfdom hands some messages built from the document (a material's name, a malformed number)
// to console_bridge as printf formats, so a '%' that reaches urdfdom is read as a conversion.
// The document is therefore read first by the XML parser urdfdom itself uses, with the same
// call, so that '%' is found however it is spelled (a character reference, CDATA, a comment
// opener inside an attribute). Comments are never read by urdfdom, so they may hold one.
[[noreturn]] void refuse_percent_sign(const TiXmlBase& where, const std::string& what) {
  throw std::runtime_error("URDF parse error: line " + std::to_string(where.Row()) + ": " + what +
                           ": '%' is not accepted (urdfdom reads some names as printf formats)");
}

bool has_percent_sign(const char* text) {
  return text != nullptr && std::strchr(text, '%') != nullptr;
}

void refuse_percent_signs_below(const TiXmlNode& parent) {
  for (const TiXmlNode* node = parent.FirstChild(); node != nullptr; node = node->NextSibling()) {
    if (const TiXmlElement* element = node->ToElement()) {
      const std::string tag = element->ValueStr();
      if (has_percent_sign(tag.c_str())) refuse_percent_sign(*element, "element <" + tag + ">");
      for (const TiXmlAttribute* attribute = element->FirstAttribute(); attribute != nullptr;
           attribute = attribute->Next()) {
        if (has_percent_sign(attribute->Name()) || has_percent_sign(attribute->Value())) {
          refuse_percent_sign(
              *attribute, "attribute '" + std::string(attribute->Name()) + "' of <" + tag + ">");
        }
      }
      refuse_percent_signs_below(*element);
    } else if (const TiXmlText* text = node->ToText()) {
      if (has_percent_sign(text->Value())) {
        const TiXmlElement* owner = parent.ToElement();
        refuse_percent_sign(
            *text, owner != nullptr ? "text of <" + owner->ValueStr() + ">" : std::string("text"));
      }
    }
  }
}

void refuse_percent_signs(const std::string& xml) {
  TiXmlDocument document;
  document.Parse(xml.c_str());
  // A document the parser refuses is left to urdfdom, whose message for it is the parser's own
  // fixed description.
  if (document.Error()) return;
  refuse_percent_signs_below(document);
}

urdf::ModelInterfaceSharedPtr parse_with_captured_errors(const std::string& xml) {
  refuse_percent_signs(xml);
  static std::mutex console_mutex;
  const std::lock_guard lock(console_mutex);
  CapturingOutputHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr parsed = urdf::parseURDF(xml);
  console_bridge::restorePreviousOutputHandler();
  if (!parsed) {
    throw std::runtime_error("URDF parse error: " + (handler.errors().empty()
                                                         ? std::string("unknown reason")
                                                         : handler.errors()));
  }
  return parsed;
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  result.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  result.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  return result;
}

Geometry convert_geometry(const urdf::Link& link, const urdf::GeometrySharedPtr& geometry) {
  if (!geometry) fail("link", link.name, "collision without geometry");
  switch (geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(*geometry);
      const Eigen::Vector3d size(box.dim.x, box.dim.y, box.dim.z);
      if (!(size.minCoeff() > 0.0)) fail("link", link.name, "box size must be positive");
      return Box{size};
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(*geometry);
      if (!(cylinder.radius > 0.0 && cylinder.length > 0.0)) {
        fail("link", link.name, "cylinder radius and length must be positive");
      }
      return Cylinder{cylinder.radius, cylinder.length};
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const urdf::Sphere&>(*geometry);
      if (!(sphere.radius > 0.0)) fail("link", link.name, "sphere radius must be positive");
      return Sphere{sphere.radius};
    }
    case urdf::Geometry::MESH:
      fail("link", link.name, "mesh geometry is not supported");
  }
  fail("link", link.name, "unknown geometry type");
}

Inertial convert_inertial(const urdf::Link& link) {
  if (!link.inertial) fail("link", link.name, "no <inertial> (every link needs a mass)");
  const urdf::Inertial& in = *link.inertial;
  Inertial result;
  result.mass = in.mass;
  result.origin = to_isometry(in.origin);
  result.inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (!(std::isfinite(in.mass) && in.mass > 0.0)) fail("link", link.name, "mass must be positive");
  if (!result.inertia.allFinite()) fail("link", link.name, "inertia is not finite");
  const Eigen::Vector3d principal =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(result.inertia, Eigen::EigenvaluesOnly)
          .eigenvalues();
  if (!(principal.minCoeff() > 0.0)) fail("link", link.name, "inertia is not positive definite");
  // A rigid body's principal moments obey the triangle inequality; a tensor that does not
  // cannot come from any mass distribution and makes the dynamics non-physical.
  const double slack = 1e-9 * principal.sum();
  for (int i = 0; i < 3; ++i) {
    if (principal[i] > principal.sum() - principal[i] + slack) {
      fail("link", link.name, "inertia violates the triangle inequality of principal moments");
    }
  }
  return result;
}

JointType convert_joint_type(const urdf::Joint& joint) {
  switch (joint.type) {
    case urdf::Joint::REVOLUTE:
      return JointType::revolute;
    case urdf::Joint::CONTINUOUS:
      return JointType::continuous;
    case urdf::Joint::PRISMATIC:
      return JointType::prismatic;
    case urdf::Joint::FIXED:
      return JointType::fixed;
    case urdf::Joint::FLOATING:
      fail("joint", joint.name, "floating joints are not supported");
    case urdf::Joint::PLANAR:
      fail("joint", joint.name, "planar joints are not supported");
    case urdf::Joint::UNKNOWN:
      break;
  }
  fail("joint", joint.name, "unknown joint type");
}

bool near(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a - b).cwiseAbs().maxCoeff() <= 1e-12;
}

}  // namespace

// Builds a RobotModel from urdfdom's tree; a friend so the model itself stays immutable.
class RobotModelBuilder {
 public:
  static RobotModel build(const urdf::ModelInterface& urdf_model) {
    RobotModel model;
    model.name_ = urdf_model.getName();
    const urdf::LinkConstSharedPtr root = urdf_model.getRoot();
    if (!root) throw std::runtime_error("URDF parse error: no root link");
    add_subtree(model, *root, -1);
    for (const Link& link : model.links_) model.total_mass_ += link.inertial.mass;
    for (Side side : kSides) {
      extract_leg(model, side);
      for (int joint : model.leg(side).joints) {
        model.joints_[static_cast<std::size_t>(joint)].group = JointGroup::leg;
      }
    }
    return model;
  }

 private:
  static void add_subtree(RobotModel& model, const urdf::Link& urdf_link, int parent_joint) {
    Link link;
    link.name = urdf_link.name;
    link.inertial = convert_inertial(urdf_link);
    link.parent_joint = parent_joint;
    for (const urdf::CollisionSharedPtr& collision : urdf_link.collision_array) {
      link.collisions.push_back(CollisionShape{collision->name,
                                               convert_geometry(urdf_link, collision->geometry),
                                               to_isometry(collision->origin)});
    }
    const int link_index = static_cast<int>(model.links_.size());
    model.links_.push_back(std::move(link));
    if (parent_joint >= 0)
      model.joints_[static_cast<std::size_t>(parent_joint)].child_link = link_index;

    for (const urdf::JointSharedPtr& urdf_joint : urdf_link.child_joints) {
      const int joint_index = static_cast<int>(model.joints_.size());
      model.joints_.push_back(convert_joint(*urdf_joint, link_index));
      model.links_[static_cast<std::size_t>(link_index)].child_joints.push_back(joint_index);
      const urdf::LinkConstSharedPtr child = find_child(urdf_link, urdf_joint->child_link_name);
      if (!child) fail("joint", urdf_joint->name, "child link not found");
      add_subtree(model, *child, joint_index);
    }
  }

  static urdf::LinkConstSharedPtr find_child(const urdf::Link& parent, const std::string& name) {
    for (const urdf::LinkSharedPtr& child : parent.child_links) {
      if (child->name == name) return child;
    }
    return nullptr;
  }

  static Joint convert_joint(const urdf::Joint& urdf_joint, int parent_link) {
    Joint joint;
    joint.name = urdf_joint.name;
    joint.type = convert_joint_type(urdf_joint);
    joint.parent_link = parent_link;
    joint.origin = to_isometry(urdf_joint.parent_to_joint_origin_transform);
    if (urdf_joint.mimic) fail("joint", joint.name, "mimic joints are not supported");
    if (!joint.movable()) return joint;

    const Eigen::Vector3d axis(urdf_joint.axis.x, urdf_joint.axis.y, urdf_joint.axis.z);
    if (!(axis.allFinite() && axis.norm() > 1e-9)) fail("joint", joint.name, "axis is zero");
    joint.axis = axis.normalized();
    if (!urdf_joint.limits) fail("joint", joint.name, "no <limit> (effort and velocity needed)");
    joint.effort = urdf_joint.limits->effort;
    joint.velocity = urdf_joint.limits->velocity;
    if (!(joint.effort > 0.0)) fail("joint", joint.name, "effort limit must be positive");
    if (!(joint.velocity > 0.0)) fail("joint", joint.name, "velocity limit must be positive");
    if (joint.has_limits()) {
      joint.lower = urdf_joint.limits->lower;
      joint.upper = urdf_joint.limits->upper;
      if (!(joint.lower <= joint.upper)) fail("joint", joint.name, "lower limit above upper limit");
    } else {
      joint.lower = -std::numeric_limits<double>::infinity();
      joint.upper = std::numeric_limits<double>::infinity();
    }
    return joint;
  }

  // Checks one leg joint against the structure the analytic IK assumes and returns it.
  static const Joint& leg_joint(const RobotModel& model, Side side, LegJoint which,
                                const Eigen::Vector3d& expected_axis, int expected_parent_link) {
    const std::string name =
        std::string(side == Side::left ? "l_" : "r_") + std::string(leg_joint_suffix(which));
    const std::optional<int> index = model.find_joint(name);
    if (!index) fail("joint", name, "not found (the leg kinematics are located by name)");
    const Joint& joint = model.joint(*index);
    if (joint.type != JointType::revolute) fail("joint", name, "leg joints must be revolute");
    if (!near(joint.axis, expected_axis)) {
      fail("joint", name, "leg IK needs axis " + format_vector(expected_axis));
    }
    if (joint.parent_link != expected_parent_link) {
      fail("joint", name, "must follow the previous leg joint");
    }
    if (!joint.origin.linear().isIdentity(1e-12)) {
      fail("joint", name, "leg IK needs joint frames parallel to the pelvis frame");
    }
    return joint;
  }

  static void extract_leg(RobotModel& model, Side side) {
    LegChain& leg = model.legs_[static_cast<std::size_t>(side)];
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
    const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    const std::array<Eigen::Vector3d, kLegJointCount> axes = {z, x, y, y, y, x};

    int parent_link = 0;
    for (int i = 0; i < kLegJointCount; ++i) {
      const auto which = static_cast<LegJoint>(i);
      const Joint& joint =
          leg_joint(model, side, which, axes[static_cast<std::size_t>(i)], parent_link);
      const int index = model.find_joint(joint.name).value();
      leg.joints[static_cast<std::size_t>(i)] = index;
      leg.lower[static_cast<std::size_t>(i)] = joint.lower;
      leg.upper[static_cast<std::size_t>(i)] = joint.upper;
      parent_link = joint.child_link;
    }
    auto joint_at = [&](LegJoint which) -> const Joint& {
      return model.joint(leg.joints[static_cast<std::size_t>(which)]);
    };
    auto offset = [&](LegJoint which) -> Eigen::Vector3d {
      return joint_at(which).origin.translation();
    };
    const auto require = [&](LegJoint which, bool ok, std::string_view what) {
      if (!ok) fail("joint", joint_at(which).name, what);
    };
    require(LegJoint::hip_roll, offset(LegJoint::hip_roll).head<2>().isZero(1e-12),
            "the hip roll axis must meet the hip yaw axis");
    require(LegJoint::hip_pitch, offset(LegJoint::hip_pitch).isZero(1e-12),
            "the hip pitch axis must meet the hip roll axis");
    require(LegJoint::knee,
            offset(LegJoint::knee).head<2>().isZero(1e-12) && offset(LegJoint::knee).z() < 0.0,
            "the knee must be straight below the hip point");
    require(LegJoint::ankle_pitch,
            offset(LegJoint::ankle_pitch).head<2>().isZero(1e-12) &&
                offset(LegJoint::ankle_pitch).z() < 0.0,
            "the ankle must be straight below the knee");
    require(LegJoint::ankle_roll, offset(LegJoint::ankle_roll).isZero(1e-12),
            "the ankle roll axis must meet the ankle pitch axis");

    leg.hip_in_pelvis = offset(LegJoint::hip_yaw) + offset(LegJoint::hip_roll);
    leg.thigh_length = -offset(LegJoint::knee).z();
    leg.shank_length = -offset(LegJoint::ankle_pitch).z();

    Foot& foot = model.feet_[static_cast<std::size_t>(side)];
    foot.link = joint_at(LegJoint::ankle_roll).child_link;
    const Link& foot_link = model.link(foot.link);
    double lowest = std::numeric_limits<double>::infinity();
    for (int pad = 0; pad < kPadCount; ++pad) {
      const std::string_view pad_name = kPadCollisionNames[static_cast<std::size_t>(pad)];
      const auto found =
          std::find_if(foot_link.collisions.begin(), foot_link.collisions.end(),
                       [&](const CollisionShape& shape) { return shape.name == pad_name; });
      if (found == foot_link.collisions.end()) {
        fail("link", foot_link.name, "no collision named '" + std::string(pad_name) + "'");
      }
      const Box* box = std::get_if<Box>(&found->geometry);
      if (box == nullptr || !found->origin.linear().isIdentity(1e-12)) {
        fail("link", foot_link.name,
             "FSR pad '" + std::string(pad_name) + "' must be an axis-aligned box");
      }
      FsrPad& fsr = foot.pads[static_cast<std::size_t>(pad)];
      fsr.collision_index = static_cast<int>(found - foot_link.collisions.begin());
      fsr.center = found->origin.translation();
      fsr.size = box->size;
      lowest = std::min(lowest, fsr.center.z() - 0.5 * fsr.size.z());
    }
    leg.ankle_to_sole = -lowest;
  }
};

RobotModel RobotModel::from_string(const std::string& urdf_xml) {
  return RobotModelBuilder::build(*parse_with_captured_errors(urdf_xml));
}

RobotModel RobotModel::from_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open URDF file '" + path.string() + "'");
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return from_string(text.str());
  } catch (const std::runtime_error& error) {
    throw std::runtime_error(path.string() + ": " + error.what());
  }
}

std::optional<int> RobotModel::find_link(std::string_view name) const {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == name) return static_cast<int>(i);
  }
  return std::nullopt;
}

std::optional<int> RobotModel::find_joint(std::string_view name) const {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == name) return static_cast<int>(i);
  }
  return std::nullopt;
}

int RobotModel::joint_index(std::string_view name) const {
  const std::optional<int> index = find_joint(name);
  if (!index) throw std::out_of_range("no joint named '" + std::string(name) + "'");
  return *index;
}

Eigen::Isometry3d joint_motion(const Joint& joint, double position) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  if (joint.type == JointType::revolute || joint.type == JointType::continuous) {
    motion.linear() = Eigen::AngleAxisd(position, joint.axis).toRotationMatrix();
  } else if (joint.type == JointType::prismatic) {
    motion.translation() = position * joint.axis;
  }
  return motion;
}

std::vector<Eigen::Isometry3d> link_poses(const RobotModel& model,
                                          std::span<const double> joint_positions) {
  if (joint_positions.size() != model.joints().size()) {
    throw std::invalid_argument("link_poses: one position per joint expected");
  }
  std::vector<Eigen::Isometry3d> poses(model.links().size(), Eigen::Isometry3d::Identity());
  for (std::size_t j = 0; j < model.joints().size(); ++j) {
    const Joint& joint = model.joints()[j];
    poses[static_cast<std::size_t>(joint.child_link)] =
        poses[static_cast<std::size_t>(joint.parent_link)] * joint.origin *
        joint_motion(joint, joint_positions[j]);
  }
  return poses;
}

VerticalExtent collision_vertical_extent(const RobotModel& model,
                                         std::span<const Eigen::Isometry3d> link_poses) {
  VerticalExtent extent{std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  for (std::size_t l = 0; l < model.links().size(); ++l) {
    for (const CollisionShape& shape : model.links()[l].collisions) {
      const Eigen::Isometry3d pose = link_poses[l] * shape.origin;
      const Eigen::Vector3d up_in_shape = pose.linear().row(2).transpose();
      double half_height = 0.0;
      if (const Box* box = std::get_if<Box>(&shape.geometry)) {
        half_height = 0.5 * up_in_shape.cwiseAbs().dot(box->size);
      } else if (const Cylinder* cylinder = std::get_if<Cylinder>(&shape.geometry)) {
        const double axis_up = std::abs(up_in_shape.z());
        half_height = 0.5 * cylinder->length * axis_up +
                      cylinder->radius * std::sqrt(std::max(0.0, 1.0 - axis_up * axis_up));
      } else {
        half_height = std::get<Sphere>(shape.geometry).radius;
      }
      const double centre = pose.translation().z();
      extent.lowest = std::min(extent.lowest, centre - half_height);
      extent.highest = std::max(extent.highest, centre + half_height);
    }
  }
  return extent;
}

RobotModel RobotModel::with_error(const ModelError& error) const {
  const auto positive = [](double scale) { return std::isfinite(scale) && scale > 0.0; };
  if (!positive(error.effort_scale)) {
    throw std::invalid_argument("model error: the effort scale must be positive");
  }
  if (!error.link_mass_scale.empty() && error.link_mass_scale.size() != links_.size()) {
    throw std::invalid_argument("model error: " + std::to_string(error.link_mass_scale.size()) +
                                " mass scales for " + std::to_string(links_.size()) + " links");
  }
  RobotModel erred = *this;
  if (!error.link_mass_scale.empty()) {
    erred.total_mass_ = 0.0;
    for (std::size_t i = 0; i < erred.links_.size(); ++i) {
      const double scale = error.link_mass_scale[i];
      if (!positive(scale))
        throw std::invalid_argument("model error: a mass scale must be positive");
      erred.links_[i].inertial.mass *= scale;
      erred.links_[i].inertial.inertia *= scale;
      erred.total_mass_ += erred.links_[i].inertial.mass;
    }
  }
  if (error.effort_scale != 1.0) {
    for (Joint& joint : erred.joints_) joint.effort *= error.effort_scale;
  }
  return erred;
}

}  // namespace evocpg::sim

#include "sim/mujoco_model.hpp"

#include <tinyxml.h>

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace evocpg::sim {
namespace {

// Shortest text that reads back as the same double, so the compiled model holds exactly the
// numbers of the RobotModel and the settings.
std::string number(double value) {
  std::array<char, 32> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  if (error != std::errc{}) throw std::runtime_error("MJCF: unprintable number");
  return {buffer.data(), end};
}

std::string numbers(std::initializer_list<double> values) {
  std::string text;
  for (double v : values) {
    if (!text.empty()) text += ' ';
    text += number(v);
  }
  return text;
}

std::string vector_text(const Eigen::Vector3d& v) {
  return numbers({v.x(), v.y(), v.z()});
}

std::string quaternion_text(const Eigen::Matrix3d& rotation) {
  const Eigen::Quaterniond q(rotation);
  return numbers({q.w(), q.x(), q.y(), q.z()});
}

TiXmlElement* add(TiXmlNode* parent, const char* tag) {
  return parent->LinkEndChild(new TiXmlElement(tag))->ToElement();
}

void set_pose(TiXmlElement* element, const Eigen::Isometry3d& pose) {
  element->SetAttribute("pos", vector_text(pose.translation()));
  element->SetAttribute("quat", quaternion_text(pose.linear()));
}

void add_inertial(TiXmlElement* body, const Inertial& inertial) {
  // fullinertia is read in the body frame, so the URDF's inertial rotation is applied here
  // and MuJoCo finds the principal axes itself.
  const Eigen::Matrix3d& r = inertial.origin.linear();
  const Eigen::Matrix3d inertia = r * inertial.inertia * r.transpose();
  TiXmlElement* element = add(body, "inertial");
  element->SetAttribute("pos", vector_text(inertial.origin.translation()));
  element->SetAttribute("mass", number(inertial.mass));
  element->SetAttribute("fullinertia", numbers({inertia(0, 0), inertia(1, 1), inertia(2, 2),
                                                inertia(0, 1), inertia(0, 2), inertia(1, 2)}));
}

void add_geom(TiXmlElement* body, const CollisionShape& shape, bool collides,
              const std::string& name) {
  TiXmlElement* geom = add(body, "geom");
  if (!name.empty()) geom->SetAttribute("name", name);
  if (const Box* box = std::get_if<Box>(&shape.geometry)) {
    geom->SetAttribute("type", "box");
    geom->SetAttribute("size", vector_text(0.5 * box->size));
  } else if (const Cylinder* cylinder = std::get_if<Cylinder>(&shape.geometry)) {
    geom->SetAttribute("type", "cylinder");  // along z, as in URDF
    geom->SetAttribute("size", numbers({cylinder->radius, 0.5 * cylinder->length}));
  } else {
    geom->SetAttribute("type", "sphere");
    geom->SetAttribute("size", number(std::get<Sphere>(shape.geometry).radius));
  }
  set_pose(geom, shape.origin);
  // contype 1 / conaffinity 0 on the robot and the reverse on the ground: a pair collides when
  // one's contype meets the other's conaffinity, so robot-ground pairs do and robot-robot
  // pairs (self-collision, off as in the Bullet world) do not.
  geom->SetAttribute("contype", collides ? "1" : "0");
  geom->SetAttribute("conaffinity", "0");
}

class MjcfBuilder {
 public:
  MjcfBuilder(const RobotModel& model, const WorldSettings& settings,
              const std::vector<std::optional<double>>& locked_angles)
      : model_(model), settings_(settings), locked_(locked_angles) {}

  std::string build() {
    TiXmlDocument document;
    TiXmlElement* root = add(&document, "mujoco");
    root->SetAttribute("model", model_.name());
    TiXmlElement* compiler = add(root, "compiler");
    compiler->SetAttribute("angle", "radian");
    // The masses and inertias are the URDF's; geoms only collide.
    compiler->SetAttribute("inertiafromgeom", "false");
    add_options(root);
    add_defaults(root);
    TiXmlElement* world = add(root, "worldbody");
    add_ground(world);
    // The base is placed by the World from its InitialState, not by the model.
    add_link(world, 0, Eigen::Isometry3d::Identity());
    add_actuators(root);
    TiXmlPrinter printer;
    printer.SetIndent("  ");
    document.Accept(&printer);
    return printer.CStr();
  }

 private:
  void add_options(TiXmlElement* root) const {
    const MujocoSettings& mj = settings_.mujoco;
    TiXmlElement* option = add(root, "option");
    option->SetAttribute("timestep", number(settings_.time_step));
    option->SetAttribute("gravity", numbers({0.0, 0.0, -settings_.gravity}));
    option->SetAttribute(
        "integrator", mj.integrator == MujocoSettings::Integrator::implicit ? "implicit" : "Euler");
    option->SetAttribute("cone", mj.elliptic_cone ? "elliptic" : "pyramidal");
    option->SetAttribute("impratio", number(mj.impratio));
    constexpr std::array<const char*, 3> kSolvers{"Newton", "CG", "PGS"};
    option->SetAttribute("solver", kSolvers[static_cast<std::size_t>(mj.solver)]);
    option->SetAttribute("iterations", std::to_string(mj.iterations));
    option->SetAttribute("tolerance", number(mj.tolerance));
    // MuJoCo sizes its arena from these bounds and clears it when the data is made, so they
    // are kept to what the robot can use: a box on a plane touches it with at most its 8
    // corners, a contact takes at most 2 (condim - 1) rows (one if frictionless), and every
    // joint can add a limit row. A step that would exceed them is reported as divergence.
    const int contacts = 8 * colliding_geoms();
    const int rows_per_contact =
        mj.condim == 1 ? 1 : (mj.elliptic_cone ? mj.condim : 2 * (mj.condim - 1));
    TiXmlElement* size = add(root, "size");
    size->SetAttribute("nconmax", std::to_string(contacts));
    size->SetAttribute("njmax", std::to_string(contacts * rows_per_contact + model_.joint_count()));
  }

  void add_defaults(TiXmlElement* root) const {
    const MujocoSettings& mj = settings_.mujoco;
    TiXmlElement* geom = add(add(root, "default"), "geom");
    geom->SetAttribute("condim", std::to_string(mj.condim));
    // MuJoCo takes the larger of two geoms' frictions; both carry the ground's coefficient,
    // as the Bullet world does through its product with 1.
    geom->SetAttribute("friction", numbers({settings_.ground_friction, 0.005, 0.0001}));
    geom->SetAttribute("solref", numbers({mj.contact_time_constant, mj.contact_damping_ratio}));
    const auto& imp = mj.contact_impedance;
    geom->SetAttribute("solimp", numbers({imp[0], imp[1], imp[2]}));
  }

  void add_ground(TiXmlElement* world) const {
    TiXmlElement* ground = add(world, "geom");
    ground->SetAttribute("name", "ground");
    ground->SetAttribute("type", "plane");
    ground->SetAttribute("size", "0 0 1");
    const Eigen::Quaterniond tilt =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), ground_normal(settings_));
    ground->SetAttribute("quat", numbers({tilt.w(), tilt.x(), tilt.y(), tilt.z()}));
    ground->SetAttribute("contype", "0");
    ground->SetAttribute("conaffinity", "1");
  }

  int colliding_geoms() const {
    int count = 0;
    for (int l = 0; l < model_.link_count(); ++l) {
      if (settings_.body_contact || foot_side(l) >= 0) {
        count += static_cast<int>(model_.link(l).collisions.size());
      }
    }
    return count;
  }

  int foot_side(int link) const {
    for (Side side : kSides) {
      if (model_.foot(side).link == link) return static_cast<int>(side);
    }
    return -1;
  }

  void add_link(TiXmlElement* parent, int index, const Eigen::Isometry3d& pose) {
    const Link& link = model_.link(index);
    TiXmlElement* body = add(parent, "body");
    body->SetAttribute("name", link.name);
    set_pose(body, pose);
    if (link.parent_joint < 0) {
      add(body, "freejoint")->SetAttribute("name", "base");
    } else {
      const Joint& joint = model_.joint(link.parent_joint);
      if (joint.movable() && !locked_[static_cast<std::size_t>(link.parent_joint)]) {
        TiXmlElement* element = add(body, "joint");
        element->SetAttribute("name", joint.name);
        element->SetAttribute("type", joint.type == JointType::prismatic ? "slide" : "hinge");
        element->SetAttribute("axis", vector_text(joint.axis));
        if (joint.has_limits()) {
          element->SetAttribute("limited", "true");
          element->SetAttribute("range", numbers({joint.lower, joint.upper}));
        }
        if (mujoco_servo_damping_on_joint(settings_.mujoco)) {
          element->SetAttribute("damping", number(mujoco_servo_damping(settings_.mujoco, joint)));
        }
        if (settings_.mujoco.armature > 0.0) {
          element->SetAttribute("armature", number(settings_.mujoco.armature));
        }
      }
    }
    if (link.inertial.mass > 0.0) add_inertial(body, link.inertial);
    const int side = foot_side(index);
    for (std::size_t c = 0; c < link.collisions.size(); ++c) {
      std::string name;
      if (side >= 0) {
        for (int pad = 0; pad < kPadCount; ++pad) {
          const auto& pads = model_.foot(kSides[static_cast<std::size_t>(side)]).pads;
          if (pads[static_cast<std::size_t>(pad)].collision_index == static_cast<int>(c)) {
            name = mujoco_pad_geom_name(model_, kSides[static_cast<std::size_t>(side)], pad);
          }
        }
      }
      add_geom(body, link.collisions[c], side >= 0 || settings_.body_contact, name);
    }
    for (int j : link.child_joints) {
      const Joint& joint = model_.joint(j);
      const std::optional<double>& locked = locked_[static_cast<std::size_t>(j)];
      add_link(body, joint.child_link,
               locked ? joint.origin * joint_motion(joint, *locked) : joint.origin);
    }
  }

  // One actuator per driven joint. Implicit: a velocity servo, force = kv (ctrl - qdot) with
  // |force| <= effort and the World setting ctrl to the velocity Bullet's motor would ask for,
  // |ctrl| <= velocity limit. Euler: a motor whose torque ctrl the World sets to kv times
  // that velocity.
  void add_actuators(TiXmlElement* root) const {
    TiXmlElement* actuators = add(root, "actuator");
    for (int j = 0; j < model_.joint_count(); ++j) {
      const Joint& joint = model_.joint(j);
      if (!joint.movable() || locked_[static_cast<std::size_t>(j)]) continue;
      const bool motor = mujoco_servo_damping_on_joint(settings_.mujoco);
      TiXmlElement* servo = add(actuators, motor ? "motor" : "velocity");
      servo->SetAttribute("name", joint.name);
      servo->SetAttribute("joint", joint.name);
      if (!motor) {
        servo->SetAttribute("kv", number(mujoco_servo_damping(settings_.mujoco, joint)));
        servo->SetAttribute("ctrllimited", "true");
        servo->SetAttribute("ctrlrange", numbers({-joint.velocity, joint.velocity}));
        servo->SetAttribute("forcelimited", "true");
        servo->SetAttribute("forcerange", numbers({-joint.effort, joint.effort}));
      }
    }
  }

  const RobotModel& model_;
  const WorldSettings& settings_;
  const std::vector<std::optional<double>>& locked_;
};

}  // namespace

std::string mujoco_pad_geom_name(const RobotModel& model, Side side, int pad) {
  const Foot& foot = model.foot(side);
  const FsrPad& fsr = foot.pads.at(static_cast<std::size_t>(pad));
  return model.link(foot.link).name + "/" +
         model.link(foot.link).collisions.at(static_cast<std::size_t>(fsr.collision_index)).name;
}

double mujoco_servo_damping(const MujocoSettings& settings, const Joint& joint) {
  return joint.group == JointGroup::leg ? settings.leg_servo_damping
                                        : settings.upper_body_servo_damping;
}

bool mujoco_servo_damping_on_joint(const MujocoSettings& settings) {
  return settings.integrator == MujocoSettings::Integrator::euler;
}

std::string mujoco_model_xml(const RobotModel& model, const WorldSettings& settings,
                             const std::vector<std::optional<double>>& locked_angles) {
  return MjcfBuilder(model, settings, locked_angles).build();
}

}  // namespace evocpg::sim

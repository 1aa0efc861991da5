#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include "sim/engines.hpp"
#include "sim/mujoco_compiled_model.hpp"
#include "sim/mujoco_model.hpp"

namespace evocpg::sim {
namespace {

// MuJoCo reports errors through a process-wide handler that by default prints and exits;
// thrown instead, an error fails the one rollout that met it. Its warnings (a bad
// acceleration, a full contact buffer) are read from mjData after every step instead, so the
// handler only keeps them off stdout and out of MUJOCO_LOG.TXT.
[[noreturn]] void throw_mujoco_error(const char* message) {
  throw std::runtime_error(std::string("MuJoCo: ") + message);
}
void ignore_mujoco_warning(const char*) {}

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = throw_mujoco_error;
    mju_user_warning = ignore_mujoco_warning;
  });
}

struct DataDeleter {
  void operator()(mjData* data) const { mj_deleteData(data); }
};

int id_of(const mjModel* model, mjtObj type, const std::string& name) {
  const int id = mj_name2id(model, type, name.c_str());
  if (id < 0) throw std::runtime_error("MuJoCo: the compiled model has no '" + name + "'");
  return id;
}

Eigen::Matrix3d rotation_of(const mjtNum* row_major) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) r(i, k) = row_major[3 * i + k];
  }
  return r;
}

// The warnings after which the state MuJoCo hands back is not the continuation of the walk
// (a bad acceleration even resets it to the initial pose) or misses contacts.
constexpr std::array<std::pair<int, const char*>, 6> kFatalWarnings{{
    {mjWARN_BADQPOS, "bad joint position"},
    {mjWARN_BADQVEL, "bad joint velocity"},
    {mjWARN_BADQACC, "bad acceleration (simulation reset)"},
    {mjWARN_BADCTRL, "bad control"},
    {mjWARN_CONTACTFULL, "contact buffer full"},
    {mjWARN_CNSTRFULL, "constraint buffer full"},
}};

}  // namespace

// The MuJoCo engine. The model is compiled from the generated MJCF, once for every World of
// the same document (see mujoco_compiled_model.hpp); each World steps its own mjData, so a
// World is a function of its arguments alone, as a Bullet one is. A plain class, as
// BulletWorld is: private to this file, so MuJoCo's types never reach a header.
class MujocoWorld final : public World {
 public:
  MujocoWorld(std::shared_ptr<const RobotModel> model, const WorldSettings& settings,
              const InitialState& initial)
      : World(std::move(model), settings, initial) {
    install_mujoco_handlers();
    mj_model_ =
        compiled_mujoco_model(mujoco_model_xml(this->model(), this->settings(), locked_angles()));
    data_.reset(mj_makeData(mj_model_.get()));
    if (!data_) throw std::runtime_error("MuJoCo: cannot allocate the simulation data");
    index_model(initial);
    place(initial);
    // Positions and contacts of the initial state, as after a step (see step()).
    mj_step1(mj_model_.get(), data_.get());
  }

  void push_base(const Eigen::Vector3d& force) override {
    mjtNum* applied = data_->xfrc_applied + 6 * pelvis_;
    for (int i = 0; i < 3; ++i) applied[i] += force[i];
  }

  BaseState base_state() const override {
    const mjtNum* qpos = data_->qpos;
    const mjtNum* qvel = data_->qvel;
    BaseState state;
    state.position = Eigen::Vector3d(qpos[0], qpos[1], qpos[2]);
    state.orientation = Eigen::Quaterniond(qpos[3], qpos[4], qpos[5], qpos[6]);
    const Eigen::Matrix3d r = state.orientation.normalized().toRotationMatrix();
    // Z-Y-X Euler angles, as Bullet's getEulerZYX reads them.
    state.yaw = std::atan2(r(1, 0), r(0, 0));
    state.pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
    state.roll = std::atan2(r(2, 1), r(2, 2));
    // A free joint's velocity is its frame origin's, in the world, and its angular velocity
    // in the body frame; BaseState holds the centre of mass's and the world's.
    state.angular_velocity = r * Eigen::Vector3d(qvel[3], qvel[4], qvel[5]);
    const mjtNum* com = mj_model_->body_ipos + 3 * pelvis_;
    state.linear_velocity =
        Eigen::Vector3d(qvel[0], qvel[1], qvel[2]) +
        state.angular_velocity.cross(r * Eigen::Vector3d(com[0], com[1], com[2]));
    return state;
  }

  Eigen::Isometry3d link_pose(int link) const override {
    const int body = body_.at(static_cast<std::size_t>(link));
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = rotation_of(data_->xmat + 9 * body);
    const mjtNum* p = data_->xpos + 3 * body;
    pose.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
    return pose;
  }

 private:
  void set_servo_target(int joint, double target) override {
    targets_[static_cast<std::size_t>(joint)] = target;
  }

  double driven_joint_position(int joint) const override {
    return data_->qpos[mj_model_->jnt_qposadr[joint_[static_cast<std::size_t>(joint)]]];
  }

  double driven_joint_velocity(int joint) const override {
    return data_->qvel[mj_model_->jnt_dofadr[joint_[static_cast<std::size_t>(joint)]]];
  }

  // mj_step split in two so that after step() the positions, link poses and contacts are
  // those of the new state (mj_step leaves them at the state before it): mj_step2 completes
  // the step whose positions mj_step1 evaluated, the pad forces are read from its contacts,
  // and mj_step1 then evaluates the new state.
  void step_engine(PadForces& pads) override {
    const mjModel* m = mj_model_.get();
    mjData* d = data_.get();
    for (int j = 0; j < model().joint_count(); ++j) {
      const int actuator = actuator_[static_cast<std::size_t>(j)];
      if (actuator < 0) continue;
      d->ctrl[actuator] = servo_control(j);
    }
    mj_step2(m, d);
    collect_pad_forces(pads);
    std::fill(d->xfrc_applied + 6 * pelvis_, d->xfrc_applied + 6 * pelvis_ + 3, 0.0);
    mj_step1(m, d);
  }

  std::optional<std::string> engine_divergence() const override {
    for (const auto& [warning, what] : kFatalWarnings) {
      if (data_->warning[warning].number > 0) return std::string("MuJoCo: ") + what;
    }
    return std::nullopt;
  }

  void index_model(const InitialState& initial) {
    const RobotModel& m = model();
    const mjModel* mj = mj_model_.get();
    pelvis_ = id_of(mj, mjOBJ_BODY, m.link(0).name);
    for (const Link& link : m.links()) body_.push_back(id_of(mj, mjOBJ_BODY, link.name));
    const auto joint_count = static_cast<std::size_t>(m.joint_count());
    joint_.assign(joint_count, -1);
    actuator_.assign(joint_count, -1);
    targets_.assign(joint_count, 0.0);
    for (int j = 0; j < m.joint_count(); ++j) {
      const auto index = static_cast<std::size_t>(j);
      if (!driven(j)) continue;
      joint_[index] = id_of(mj, mjOBJ_JOINT, m.joint(j).name);
      actuator_[index] = id_of(mj, mjOBJ_ACTUATOR, m.joint(j).name);
      targets_[index] = initial.joint_positions[index];
    }
    pad_of_geom_.assign(static_cast<std::size_t>(mj->ngeom), -1);
    for (Side side : kSides) {
      for (int pad = 0; pad < kPadCount; ++pad) {
        const int geom = id_of(mj, mjOBJ_GEOM, mujoco_pad_geom_name(m, side, pad));
        pad_of_geom_[static_cast<std::size_t>(geom)] = static_cast<int>(side) * kPadCount + pad;
      }
    }
  }

  void place(const InitialState& initial) {
    const Eigen::Isometry3d pelvis = initial_pelvis_pose(model(), settings(), initial);
    const Eigen::Quaterniond q(pelvis.linear());
    mjtNum* qpos = data_->qpos;
    const Eigen::Vector3d& p = pelvis.translation();
    qpos[0] = p.x();
    qpos[1] = p.y();
    qpos[2] = p.z();
    qpos[3] = q.w();
    qpos[4] = q.x();
    qpos[5] = q.y();
    qpos[6] = q.z();
    for (std::size_t j = 0; j < joint_.size(); ++j) {
      if (joint_[j] >= 0) qpos[mj_model_->jnt_qposadr[joint_[j]]] = initial.joint_positions[j];
    }
  }

  // The velocity Bullet's btMultiBodyJointMotor asks of a joint (see ServoGains):
  // bandwidth (target - q) + (1 - velocity_gain) qdot; MuJoCo clamps it to the velocity limit.
  double commanded_velocity(int joint) const {
    const ServoGains& gains = servo_gains(settings(), model().joint(joint));
    const auto index = static_cast<std::size_t>(joint);
    const double q = data_->qpos[mj_model_->jnt_qposadr[joint_[index]]];
    const double qdot = data_->qvel[mj_model_->jnt_dofadr[joint_[index]]];
    return gains.bandwidth * (targets_[index] - q) + (1.0 - gains.velocity_gain) * qdot;
  }

  // What the World sets the actuator of a joint to (see mujoco_model.hpp): the commanded
  // velocity for a velocity servo; with Euler, the motor torque kv v that with the joint's
  // damping -kv qdot gives the servo force, clamped so that the sum at the current velocity
  // stays within the effort limit.
  double servo_control(int joint) const {
    const Joint& model_joint = model().joint(joint);
    if (!mujoco_servo_damping_on_joint(settings().mujoco)) return commanded_velocity(joint);
    const double kv = mujoco_servo_damping(settings().mujoco, model_joint);
    const double velocity =
        std::clamp(commanded_velocity(joint), -model_joint.velocity, model_joint.velocity);
    const double qdot = data_->qvel[mj_model_->jnt_dofadr[joint_[static_cast<std::size_t>(joint)]]];
    return std::clamp(kv * velocity, kv * qdot - model_joint.effort,
                      kv * qdot + model_joint.effort);
  }

  void collect_pad_forces(PadForces& pads) const {
    const mjModel* m = mj_model_.get();
    const mjData* d = data_.get();
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& contact = d->contact[c];
      for (const int geom : {contact.geom1, contact.geom2}) {
        const int pad = pad_of_geom_[static_cast<std::size_t>(geom)];
        if (pad < 0) continue;
        std::array<mjtNum, 6> wrench{};
        mj_contactForce(m, d, c, wrench.data());
        pads[static_cast<std::size_t>(pad / kPadCount)]
            [static_cast<std::size_t>(pad % kPadCount)] += wrench[0];
      }
    }
  }

  std::shared_ptr<const mjModel> mj_model_;
  std::unique_ptr<mjData, DataDeleter> data_;
  int pelvis_ = -1;
  std::vector<int> body_;         // per model link
  std::vector<int> joint_;        // per model joint; -1 if it does not move
  std::vector<int> actuator_;     // per model joint; -1 if not driven
  std::vector<double> targets_;   // per model joint
  std::vector<int> pad_of_geom_;  // per MuJoCo geom: side * kPadCount + pad, or -1
};

std::unique_ptr<World> make_mujoco_world(std::shared_ptr<const RobotModel> model,
                                         const WorldSettings& settings,
                                         const InitialState& initial) {
  return std::make_unique<MujocoWorld>(std::move(model), settings, initial);
}

}  // namespace evocpg::sim

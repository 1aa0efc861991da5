#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Eigenvalues>
#include <optional>
#include <stdexcept>

#include "sim/engines.hpp"
#include "sim/leg_ik.hpp"

namespace evocpg::sim {
namespace {

static_assert(sizeof(btScalar) == sizeof(double),
              "evocpg_sim is built against the double-precision Bullet (bullet-float64)");

btVector3 to_bt(const Eigen::Vector3d& v) {
  return btVector3(v.x(), v.y(), v.z());
}
Eigen::Vector3d to_eigen(const btVector3& v) {
  return Eigen::Vector3d(v.x(), v.y(), v.z());
}

btTransform to_bt(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d& r = pose.linear();
  const btMatrix3x3 basis(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1),
                          r(2, 2));
  return btTransform(basis, to_bt(pose.translation()));
}

Eigen::Isometry3d to_eigen(const btTransform& transform) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const btMatrix3x3& basis = transform.getBasis();
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) pose.linear()(row, col) = basis[row][col];
  }
  pose.translation() = to_eigen(transform.getOrigin());
  return pose;
}

// btMultiBody puts every link frame at the link's centre of mass, aligned with its principal
// axes (it takes a diagonal inertia), so the URDF inertial frame is rotated onto them.
struct MassFrame {
  Eigen::Isometry3d com_in_link = Eigen::Isometry3d::Identity();
  Eigen::Vector3d principal_inertia = Eigen::Vector3d::Zero();
};

MassFrame mass_frame(const Inertial& inertial) {
  MassFrame frame;
  frame.com_in_link = inertial.origin;
  const Eigen::Matrix3d& inertia = inertial.inertia;
  if (inertia.isDiagonal(0.0)) {
    // Keeping the frame unrotated when it already is principal keeps the COM frames aligned
    // with the link frames, which is what one expects when reading link poses.
    frame.principal_inertia = inertia.diagonal();
    return frame;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia);
  Eigen::Matrix3d axes = solver.eigenvectors();
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  frame.com_in_link.linear() = inertial.origin.linear() * axes;
  frame.principal_inertia = solver.eigenvalues();
  return frame;
}

std::unique_ptr<btCollisionShape> make_shape(const Geometry& geometry) {
  if (const Box* box = std::get_if<Box>(&geometry)) {
    return std::make_unique<btBoxShape>(to_bt(0.5 * box->size));
  }
  if (const Cylinder* cylinder = std::get_if<Cylinder>(&geometry)) {
    // URDF cylinders run along z.
    return std::make_unique<btCylinderShapeZ>(
        btVector3(cylinder->radius, cylinder->radius, 0.5 * cylinder->length));
  }
  return std::make_unique<btSphereShape>(std::get<Sphere>(geometry).radius);
}

// Deleter for objects that a btMultiBodyDynamicsWorld references but does not own: each is
// taken out of the world before it is deleted, so the world never holds a dangling pointer.
struct RemoveFromWorld {
  btMultiBodyDynamicsWorld* world = nullptr;
  void operator()(btMultiBodyConstraint* constraint) const {
    world->removeMultiBodyConstraint(constraint);
    delete constraint;
  }
  void operator()(btMultiBody* body) const {
    world->removeMultiBody(body);
    delete body;
  }
  void operator()(btCollisionObject* object) const {
    world->removeCollisionObject(object);
    delete object;
  }
};
template <typename T>
using InWorld = std::unique_ptr<T, RemoveFromWorld>;

// The Bullet engine: a btMultiBodyDynamicsWorld with the robot as one btMultiBody. A plain
// class, as MujocoWorld is: it is private to this file, so Bullet's types never reach a header
// and a pointer to an implementation would hide nothing.
class BulletWorld final : public World {
 public:
  BulletWorld(std::shared_ptr<const RobotModel> model, const WorldSettings& settings,
              const InitialState& initial);

  void push_base(const Eigen::Vector3d& force) override;
  BaseState base_state() const override;
  Eigen::Isometry3d link_pose(int link) const override;

 private:
  void set_servo_target(int joint, double target) override;
  double driven_joint_position(int joint) const override;
  double driven_joint_velocity(int joint) const override;
  void step_engine(PadForces& pads) override;

  void configure_world();
  void assign_bodies();
  void build_body(const InitialState& initial);
  void add_colliders();
  // The compound shape of body b, its owner's shapes first; sets foot[s] if it holds foot s.
  std::unique_ptr<btCompoundShape> compound_shape(std::size_t b,
                                                  const std::array<int, 2>& foot_links,
                                                  std::array<bool, 2>& foot);
  void add_constraints(const InitialState& initial);
  void collect_pad_forces(PadForces& pads) const;
  bool merged(int link) const { return owner_[static_cast<std::size_t>(link)] != link; }
  // Bullet link index of the body that moves with a joint, -1 if the joint is not driven.
  int driven_link(int joint) const {
    // A moving joint's child always owns its body; only rigid joints' children are merged.
    return driven(joint) ? bullet_link_[static_cast<std::size_t>(model().joint(joint).child_link)]
                         : -1;
  }

  // Declaration order is destruction order reversed: everything registered in the world is
  // removed (constraints, then colliders, then the body) before the world itself goes, and
  // the shapes outlive the colliders that use them.
  std::unique_ptr<btDefaultCollisionConfiguration> collision_configuration_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btMultiBodyConstraintSolver> solver_;
  std::unique_ptr<btMultiBodyDynamicsWorld> world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::unique_ptr<btDefaultMotionState> ground_motion_state_;
  InWorld<btRigidBody> ground_;
  InWorld<btMultiBody> body_;
  std::vector<InWorld<btMultiBodyLinkCollider>> colliders_;  // per body
  std::vector<InWorld<btMultiBodyConstraint>> constraints_;

  // Per model link: the model link whose Bullet body carries it (itself unless it is merged
  // into an ancestor, see BulletSettings::merge_rigid_links) and its frame in that link's frame.
  std::vector<int> owner_;
  std::vector<Eigen::Isometry3d> in_owner_;
  // Per model link that owns a body: its Bullet link index (-1 for the base).
  std::vector<int> bullet_link_;
  std::vector<int> bodies_;                     // the owning model links, parents first
  std::vector<std::vector<int>> body_parts_;    // per body: its model links, the owner first
  std::vector<MassFrame> mass_frames_;          // per model link; of the whole body if it owns one
  std::vector<double> body_masses_;             // per model link; of the whole body if it owns one
  std::vector<btMultiBodyJointMotor*> motors_;  // per joint; null if not driven
  // Per side, compound child index of the foot collider -> pad, or -1 for other geometry.
  std::array<std::vector<int>, 2> pad_of_child_;
  std::array<int, 2> foot_bullet_links_{-2, -2};
};

void BulletWorld::configure_world() {
  // One robot on a plane makes a few dozen manifolds and algorithms; Bullet's default pools
  // of 4096 each are touched page by page when a fresh world is built, which costs a short
  // rollout more than its first steps.
  btDefaultCollisionConstructionInfo pools;
  pools.m_defaultMaxPersistentManifoldPoolSize = 64;
  pools.m_defaultMaxCollisionAlgorithmPoolSize = 64;
  collision_configuration_ = std::make_unique<btDefaultCollisionConfiguration>(pools);
  dispatcher_ = std::make_unique<btCollisionDispatcher>(collision_configuration_.get());
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  solver_ = std::make_unique<btMultiBodyConstraintSolver>();
  world_ = std::make_unique<btMultiBodyDynamicsWorld>(
      dispatcher_.get(), broadphase_.get(), solver_.get(), collision_configuration_.get());
  world_->setGravity(btVector3(0, 0, -settings().gravity));
  const BulletSettings& s = settings().bullet;
  btContactSolverInfo& info = world_->getSolverInfo();
  info.m_numIterations = s.iterations;
  info.m_erp2 = s.contact_erp;
  info.m_frictionERP = s.friction_erp;
  info.m_erp = s.joint_erp;
  info.m_linearSlop = s.linear_slop;
  info.m_warmstartingFactor = s.warmstarting_factor;
  info.m_articulatedWarmstartingFactor = s.warmstarting_factor;
  if (s.articulated_warmstarting) info.m_solverMode |= SOLVER_USE_ARTICULATED_WARMSTARTING;
  if (!s.implicit_cone_friction) info.m_solverMode |= SOLVER_DISABLE_IMPLICIT_CONE_FRICTION;

  auto& plane = shapes_.emplace_back(
      std::make_unique<btStaticPlaneShape>(to_bt(ground_normal(settings())), 0));
  ground_motion_state_ = std::make_unique<btDefaultMotionState>();
  btRigidBody::btRigidBodyConstructionInfo ground_info(0.0, ground_motion_state_.get(),
                                                       plane.get());
  ground_ = InWorld<btRigidBody>(new btRigidBody(ground_info), RemoveFromWorld{world_.get()});
  ground_->setFriction(settings().ground_friction);
  // Only robot-ground pairs are generated; the robot's links never collide with each other.
  world_->addRigidBody(ground_.get(), btBroadphaseProxy::StaticFilter,
                       btBroadphaseProxy::DefaultFilter);
}

// The mass of a body made of several model links, in the owner's link frame: summed masses,
// the combined centre of mass and the parallel-axis sum of the inertias about it.
Inertial combined_inertial(const RobotModel& m, const std::vector<int>& links,
                           const std::vector<Eigen::Isometry3d>& in_owner) {
  Inertial combined;
  Eigen::Vector3d weighted_com = Eigen::Vector3d::Zero();
  for (int l : links) {
    const Inertial& part = m.link(l).inertial;
    combined.mass += part.mass;
    weighted_com += part.mass * (in_owner[static_cast<std::size_t>(l)] * part.origin.translation());
  }
  const Eigen::Vector3d com =
      combined.mass > 0.0 ? Eigen::Vector3d(weighted_com / combined.mass) : weighted_com;
  combined.origin.translation() = com;
  for (int l : links) {
    const Inertial& part = m.link(l).inertial;
    const Eigen::Isometry3d frame = in_owner[static_cast<std::size_t>(l)] * part.origin;
    const Eigen::Matrix3d& rotation = frame.linear();
    const Eigen::Vector3d offset = frame.translation() - com;
    combined.inertia += rotation * part.inertia * rotation.transpose() +
                        part.mass * (offset.squaredNorm() * Eigen::Matrix3d::Identity() -
                                     offset * offset.transpose());
  }
  return combined;
}

void BulletWorld::assign_bodies() {
  const RobotModel& m = model();
  const auto link_count = static_cast<std::size_t>(m.link_count());
  owner_.assign(link_count, 0);
  in_owner_.assign(link_count, Eigen::Isometry3d::Identity());
  bullet_link_.assign(link_count, -1);
  for (int l = 0; l < m.link_count(); ++l) {
    const auto index = static_cast<std::size_t>(l);
    owner_[index] = l;
    const int j = m.link(l).parent_joint;
    if (j < 0) {
      bodies_.push_back(l);
      continue;
    }
    const Joint& joint = m.joint(j);
    const bool rigid = !joint.movable() || locked_angles()[static_cast<std::size_t>(j)];
    if (settings().bullet.merge_rigid_links && rigid) {
      const auto parent = static_cast<std::size_t>(joint.parent_link);
      const double angle = locked_angles()[static_cast<std::size_t>(j)].value_or(0.0);
      owner_[index] = owner_[parent];
      in_owner_[index] = in_owner_[parent] * joint.origin * joint_motion(joint, angle);
    } else {
      bullet_link_[index] = static_cast<int>(bodies_.size()) - 1;
      bodies_.push_back(l);
    }
  }
  body_parts_.assign(bodies_.size(), {});
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    for (int l = 0; l < m.link_count(); ++l) {
      if (owner_[static_cast<std::size_t>(l)] == bodies_[b]) body_parts_[b].push_back(l);
    }
  }
  mass_frames_.assign(link_count, MassFrame{});
  body_masses_.assign(link_count, 0.0);
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const int o = bodies_[b];
    const std::vector<int>& parts = body_parts_[b];
    const Inertial inertial =
        parts.size() == 1 ? m.link(o).inertial : combined_inertial(m, parts, in_owner_);
    mass_frames_[static_cast<std::size_t>(o)] = mass_frame(inertial);
    body_masses_[static_cast<std::size_t>(o)] = inertial.mass;
  }
}

void BulletWorld::build_body(const InitialState& initial) {
  const RobotModel& m = model();
  const int joint_count = m.joint_count();
  assign_bodies();

  const MassFrame& root = mass_frames_.front();
  body_ = InWorld<btMultiBody>(
      new btMultiBody(static_cast<int>(bodies_.size()) - 1, body_masses_.front(),
                      to_bt(root.principal_inertia), /*fixedBase=*/false, /*canSleep=*/false),
      RemoveFromWorld{world_.get()});
  for (std::size_t b = 1; b < bodies_.size(); ++b) {
    const int link = bodies_[b];
    const int j = m.link(link).parent_joint;
    const Joint& joint = m.joint(j);
    const auto index = static_cast<std::size_t>(j);
    const int parent_link = owner_[static_cast<std::size_t>(joint.parent_link)];
    const MassFrame& parent = mass_frames_[static_cast<std::size_t>(parent_link)];
    const MassFrame& child = mass_frames_[static_cast<std::size_t>(link)];
    const double mass = body_masses_[static_cast<std::size_t>(link)];
    const btVector3 inertia = to_bt(child.principal_inertia);
    const int bullet_index = bullet_link_[static_cast<std::size_t>(link)];
    const int parent_index = bullet_link_[static_cast<std::size_t>(parent_link)];

    Eigen::Isometry3d parent_to_joint = joint.origin;
    if (merged(joint.parent_link)) {
      parent_to_joint = in_owner_[static_cast<std::size_t>(joint.parent_link)] * parent_to_joint;
    }
    if (locked_angles()[index]) {
      parent_to_joint = parent_to_joint * joint_motion(joint, *locked_angles()[index]);
    }
    // The recipe of Bullet's URDF importer: joint frame seen from the parent COM frame, and
    // the child link frame seen from the child COM frame.
    const btTransform offset_in_parent = to_bt(parent.com_in_link.inverse() * parent_to_joint);
    const btTransform offset_in_child = to_bt(child.com_in_link.inverse());
    const btQuaternion parent_rot_to_this =
        offset_in_child.getRotation() * offset_in_parent.inverse().getRotation();
    const btVector3 axis_in_child = quatRotate(offset_in_child.getRotation(), to_bt(joint.axis));

    if (!joint.movable() || locked_angles()[index]) {
      body_->setupFixed(bullet_index, mass, inertia, parent_index, parent_rot_to_this,
                        offset_in_parent.getOrigin(), -offset_in_child.getOrigin());
    } else if (joint.type == JointType::prismatic) {
      body_->setupPrismatic(bullet_index, mass, inertia, parent_index, parent_rot_to_this,
                            axis_in_child, offset_in_parent.getOrigin(),
                            -offset_in_child.getOrigin(), true);
    } else {
      body_->setupRevolute(bullet_index, mass, inertia, parent_index, parent_rot_to_this,
                           axis_in_child, offset_in_parent.getOrigin(),
                           -offset_in_child.getOrigin(), true);
    }
  }
  // Self-collision is off. The gaits evolved here keep the ankles at the hips' lateral
  // spacing (8.6 cm for 5 cm wide legs) and swing the arms beside the torso, so limb-limb
  // contact does not arise; neighbouring links, which do touch at a deeply bent knee, would
  // need pair filtering; and every robot-robot pair would add narrow-phase work per step.
  body_->setHasSelfCollision(false);
  body_->finalizeMultiDof();

  const std::vector<double>& positions = initial.joint_positions;
  const Eigen::Isometry3d pelvis = initial_pelvis_pose(m, settings(), initial);
  body_->setBaseWorldTransform(to_bt(pelvis * root.com_in_link));
  for (int j = 0; j < joint_count; ++j) {
    const int link = driven_link(j);
    if (link >= 0) body_->setJointPos(link, positions[static_cast<std::size_t>(j)]);
  }
}

std::unique_ptr<btCompoundShape> BulletWorld::compound_shape(std::size_t b,
                                                             const std::array<int, 2>& foot_links,
                                                             std::array<bool, 2>& foot) {
  const RobotModel& m = model();
  const int o = bodies_[b];
  const std::vector<int>& parts = body_parts_[b];
  // The owner's shapes come first and in URDF order, so a contact's child index is the
  // collision index of the owner's link (the feet's FSR pads are found that way).
  int shape_count = 0;
  for (int l : parts) shape_count += static_cast<int>(m.link(l).collisions.size());
  auto compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false, shape_count);
  const Eigen::Isometry3d link_in_com =
      mass_frames_[static_cast<std::size_t>(o)].com_in_link.inverse();
  for (int l : parts) {
    for (std::size_t s = 0; s < 2; ++s) {
      if (l != foot_links[s]) continue;
      foot[s] = true;
      pad_of_child_[s].assign(
          static_cast<std::size_t>(compound->getNumChildShapes()) + m.link(l).collisions.size(),
          -1);
      for (int pad = 0; pad < kPadCount; ++pad) {
        const int index = m.foot(kSides[s]).pads[static_cast<std::size_t>(pad)].collision_index;
        pad_of_child_[s][static_cast<std::size_t>(compound->getNumChildShapes() + index)] = pad;
      }
    }
    for (const CollisionShape& shape : m.link(l).collisions) {
      auto& child = shapes_.emplace_back(make_shape(shape.geometry));
      const Eigen::Isometry3d shape_in_com =
          merged(l) ? link_in_com * in_owner_[static_cast<std::size_t>(l)] * shape.origin
                    : link_in_com * shape.origin;
      compound->addChildShape(to_bt(shape_in_com), child.get());
    }
  }
  return compound;
}

void BulletWorld::add_colliders() {
  const RobotModel& m = model();
  std::array<int, 2> foot_links{};
  for (Side side : kSides) {
    const auto s = static_cast<std::size_t>(side);
    foot_links[s] = m.foot(side).link;
    foot_bullet_links_[s] =
        bullet_link_[static_cast<std::size_t>(owner_[static_cast<std::size_t>(foot_links[s])])];
  }

  std::vector<bool> has_geometry;
  std::vector<bool> is_foot;
  // Every body gets a collider, even one without collision geometry: Bullet assigns a
  // joint motor or limit to the simulation island of its links' colliders, and a constraint
  // between two links that have none belongs to no island and is silently never solved
  // (the hip roll joints, between two housings, would be free). Geometry-less colliders
  // are added with an empty collision mask, so they never make a contact pair.
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    std::array<bool, 2> foot{};
    std::unique_ptr<btCompoundShape> compound = compound_shape(b, foot_links, foot);
    const int shape_count = compound->getNumChildShapes();
    const int o = bodies_[b];
    const int index = bullet_link_[static_cast<std::size_t>(o)];
    auto collider = InWorld<btMultiBodyLinkCollider>(
        new btMultiBodyLinkCollider(body_.get(), index), RemoveFromWorld{world_.get()});
    collider->setCollisionShape(compound.get());
    // The contact's friction is the product of both objects' coefficients; the ground carries
    // the configured one.
    collider->setFriction(1.0);
    const std::optional<SoftContact>& contact = settings().bullet.foot_contact;
    if ((foot[0] || foot[1]) && contact) {
      collider->setContactStiffnessAndDamping(contact->stiffness, contact->damping);
    }
    if (index < 0) {
      body_->setBaseCollider(collider.get());
    } else {
      body_->getLink(index).m_collider = collider.get();
    }
    has_geometry.push_back(shape_count > 0);
    is_foot.push_back(foot[0] || foot[1]);
    shapes_.push_back(std::move(compound));
    colliders_.push_back(std::move(collider));
  }

  btAlignedObjectArray<btQuaternion> scratch_rotations;
  btAlignedObjectArray<btVector3> scratch_vectors;
  body_->forwardKinematics(scratch_rotations, scratch_vectors);
  body_->updateCollisionObjectWorldTransforms(scratch_rotations, scratch_vectors);
  for (std::size_t b = 0; b < colliders_.size(); ++b) {
    const bool touches_ground = has_geometry[b] && (settings().body_contact || is_foot[b]);
    world_->addCollisionObject(colliders_[b].get(), btBroadphaseProxy::DefaultFilter,
                               touches_ground ? btBroadphaseProxy::StaticFilter : 0);
  }
  world_->addMultiBody(body_.get());
}

void BulletWorld::add_constraints(const InitialState& initial) {
  const RobotModel& m = model();
  const double dt = settings().time_step;
  motors_.assign(static_cast<std::size_t>(m.joint_count()), nullptr);
  for (int j = 0; j < m.joint_count(); ++j) {
    const Joint& joint = m.joint(j);
    const int link = driven_link(j);
    if (link < 0) continue;
    if (joint.has_limits()) {
      auto& limit = constraints_.emplace_back(
          new btMultiBodyJointLimitConstraint(body_.get(), link, joint.lower, joint.upper),
          RemoveFromWorld{world_.get()});
      world_->addMultiBodyConstraint(limit.get());
    }
    const ServoGains& gains = servo_gains(settings(), joint);
    auto& owned = constraints_.emplace_back(
        new btMultiBodyJointMotor(body_.get(), link, 0, 0.0, joint.effort * dt),
        RemoveFromWorld{world_.get()});
    auto* motor = static_cast<btMultiBodyJointMotor*>(owned.get());
    motor->setPositionTarget(initial.joint_positions[static_cast<std::size_t>(j)],
                             gains.bandwidth * dt);
    motor->setVelocityTarget(0.0, gains.velocity_gain);
    motor->setRhsClamp(joint.velocity);
    world_->addMultiBodyConstraint(motor);
    motors_[static_cast<std::size_t>(j)] = motor;
  }
}

void BulletWorld::collect_pad_forces(PadForces& pads) const {
  const double inverse_dt = 1.0 / settings().time_step;
  const int manifold_count = dispatcher_->getNumManifolds();
  for (int i = 0; i < manifold_count; ++i) {
    const btPersistentManifold* manifold = dispatcher_->getManifoldByIndexInternal(i);
    for (int which = 0; which < 2; ++which) {
      const auto* collider =
          btMultiBodyLinkCollider::upcast(which == 0 ? manifold->getBody0() : manifold->getBody1());
      if (collider == nullptr) continue;
      for (std::size_t s = 0; s < 2; ++s) {
        if (collider->m_link != foot_bullet_links_[s]) continue;
        for (int p = 0; p < manifold->getNumContacts(); ++p) {
          const btManifoldPoint& point = manifold->getContactPoint(p);
          const int child = which == 0 ? point.m_index0 : point.m_index1;
          if (child < 0 || child >= static_cast<int>(pad_of_child_[s].size())) continue;
          const int pad = pad_of_child_[s][static_cast<std::size_t>(child)];
          if (pad >= 0) {
            pads[s][static_cast<std::size_t>(pad)] += point.getAppliedImpulse() * inverse_dt;
          }
        }
      }
    }
  }
}

BulletWorld::BulletWorld(std::shared_ptr<const RobotModel> model, const WorldSettings& settings,
                         const InitialState& initial)
    : World(std::move(model), settings, initial) {
  if (settings.bullet.iterations < 1) {
    throw std::invalid_argument("World: solver iterations must be positive");
  }
  configure_world();
  build_body(initial);
  add_colliders();
  add_constraints(initial);
}

void BulletWorld::set_servo_target(int joint, double target) {
  const ServoGains& gains = servo_gains(settings(), model().joint(joint));
  motors_[static_cast<std::size_t>(joint)]->setPositionTarget(
      target, gains.bandwidth * settings().time_step);
}

void BulletWorld::push_base(const Eigen::Vector3d& force) {
  body_->addBaseForce(btVector3(force.x(), force.y(), force.z()));
}

void BulletWorld::step_engine(PadForces& pads) {
  const double dt = settings().time_step;
  world_->stepSimulation(dt, 0, dt);
  collect_pad_forces(pads);
}

BaseState BulletWorld::base_state() const {
  const Eigen::Isometry3d pelvis =
      to_eigen(body_->getBaseWorldTransform()) * mass_frames_.front().com_in_link.inverse();
  BaseState state;
  state.position = pelvis.translation();
  state.orientation = Eigen::Quaterniond(pelvis.linear());
  btScalar yaw = 0;
  btScalar pitch = 0;
  btScalar roll = 0;
  to_bt(pelvis).getBasis().getEulerZYX(yaw, pitch, roll);
  state.roll = roll;
  state.pitch = pitch;
  state.yaw = yaw;
  state.linear_velocity = to_eigen(body_->getBaseVel());
  state.angular_velocity = to_eigen(body_->getBaseOmega());
  return state;
}

Eigen::Isometry3d BulletWorld::link_pose(int link) const {
  const int owner = owner_.at(static_cast<std::size_t>(link));
  const auto owner_index = static_cast<std::size_t>(owner);
  const Eigen::Isometry3d link_in_com = mass_frames_[owner_index].com_in_link.inverse();
  const int index = bullet_link_[owner_index];
  Eigen::Isometry3d owner_pose;
  if (index < 0) {
    owner_pose = to_eigen(body_->getBaseWorldTransform()) * link_in_com;
  } else {
    btTransform com_in_world;
    com_in_world.setBasis(body_->localFrameToWorld(index, btMatrix3x3::getIdentity()));
    com_in_world.setOrigin(body_->localPosToWorld(index, btVector3(0, 0, 0)));
    owner_pose = to_eigen(com_in_world) * link_in_com;
  }
  if (!merged(link)) return owner_pose;
  return owner_pose * in_owner_[static_cast<std::size_t>(link)];
}

double BulletWorld::driven_joint_position(int joint) const {
  return body_->getJointPos(driven_link(joint));
}

double BulletWorld::driven_joint_velocity(int joint) const {
  return body_->getJointVel(driven_link(joint));
}

}  // namespace

std::unique_ptr<World> make_bullet_world(std::shared_ptr<const RobotModel> model,
                                         const WorldSettings& settings,
                                         const InitialState& initial) {
  return std::make_unique<BulletWorld>(std::move(model), settings, initial);
}

}  // namespace evocpg::sim

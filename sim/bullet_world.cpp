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
#include <algorithm>
#include <cmath>
#include <sstream>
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

// The Bullet engine: a btMultiBodyDynamicsWorld with the robot as one btMultiBody.
class BulletWorld final : public World {
 public:
  BulletWorld(std::shared_ptr<const RobotModel> model, const WorldSettings& settings,
              const InitialState& initial);
  ~BulletWorld() override;
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;
  BulletWorld(BulletWorld&&) = delete;
  BulletWorld& operator=(BulletWorld&&) = delete;

  const RobotModel& model() const override;
  const WorldSettings& settings() const override;
  void set_joint_target(int joint, double position) override;
  void step() override;
  void push_base(const Eigen::Vector3d& force) override;
  std::int64_t step_count() const override;
  BaseState base_state() const override;
  Eigen::Isometry3d link_pose(int link) const override;
  double joint_position(int joint) const override;
  double joint_velocity(int joint) const override;
  const PadForces& pad_forces() const override;
  const PadForces& filtered_pad_forces() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace

struct BulletWorld::Impl {
  std::shared_ptr<const RobotModel> model;
  WorldSettings settings;

  // Declaration order is destruction order reversed: everything registered in the world is
  // removed (constraints, then colliders, then the body) before the world itself goes, and
  // the shapes outlive the colliders that use them.
  std::unique_ptr<btDefaultCollisionConfiguration> collision_configuration;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btBroadphaseInterface> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::unique_ptr<btDefaultMotionState> ground_motion_state;
  InWorld<btRigidBody> ground;
  InWorld<btMultiBody> body;
  std::vector<InWorld<btMultiBodyLinkCollider>> colliders;  // per body
  std::vector<InWorld<btMultiBodyConstraint>> constraints;

  // Per model link: the model link whose Bullet body carries it (itself unless it is merged
  // into an ancestor, see WorldSettings::merge_rigid_links) and its frame in that link's frame.
  std::vector<int> owner;
  std::vector<Eigen::Isometry3d> in_owner;
  // Per model link that owns a body: its Bullet link index (-1 for the base).
  std::vector<int> bullet_link;
  std::vector<int> bodies;                     // the owning model links, parents first
  std::vector<std::vector<int>> body_parts;    // per body: its model links, the owner first
  std::vector<MassFrame> mass_frames;          // per model link; of the whole body if it owns one
  std::vector<double> body_masses;             // per model link; of the whole body if it owns one
  std::vector<btMultiBodyJointMotor*> motors;  // per joint; null if not driven
  std::vector<std::optional<double>> locked_angles;  // per joint; set if frozen
  // Per side, compound child index of the foot collider -> pad, or -1 for other geometry.
  std::array<std::vector<int>, 2> pad_of_child;
  std::array<int, 2> foot_bullet_links{-2, -2};
  PadForces pad_forces{};
  PadForces filtered_pad_forces{};
  std::int64_t steps = 0;

  void configure_world();
  void assign_bodies();
  void build_body(const InitialState& initial);
  void add_colliders();
  // The compound shape of body b, its owner's shapes first; sets foot[s] if it holds foot s.
  std::unique_ptr<btCompoundShape> compound_shape(std::size_t b,
                                                  const std::array<int, 2>& foot_links,
                                                  std::array<bool, 2>& foot);
  void add_constraints(const InitialState& initial);
  void collect_pad_forces();
  bool merged(int link) const { return owner[static_cast<std::size_t>(link)] != link; }
  // Bullet link index of the body that moves with a joint, -1 if the joint moves none.
  int driven_link(int joint) const;
};

void BulletWorld::Impl::configure_world() {
  // One robot on a plane makes a few dozen manifolds and algorithms; Bullet's default pools
  // of 4096 each are touched page by page when a fresh world is built, which costs a short
  // rollout more than its first steps.
  btDefaultCollisionConstructionInfo pools;
  pools.m_defaultMaxPersistentManifoldPoolSize = 64;
  pools.m_defaultMaxCollisionAlgorithmPoolSize = 64;
  collision_configuration = std::make_unique<btDefaultCollisionConfiguration>(pools);
  dispatcher = std::make_unique<btCollisionDispatcher>(collision_configuration.get());
  broadphase = std::make_unique<btDbvtBroadphase>();
  solver = std::make_unique<btMultiBodyConstraintSolver>();
  world = std::make_unique<btMultiBodyDynamicsWorld>(dispatcher.get(), broadphase.get(),
                                                     solver.get(), collision_configuration.get());
  const SolverSettings& s = settings.solver;
  world->setGravity(btVector3(0, 0, -s.gravity));
  btContactSolverInfo& info = world->getSolverInfo();
  info.m_numIterations = s.iterations;
  info.m_erp2 = s.contact_erp;
  info.m_frictionERP = s.friction_erp;
  info.m_erp = s.joint_erp;
  info.m_linearSlop = s.linear_slop;
  info.m_warmstartingFactor = s.warmstarting_factor;
  info.m_articulatedWarmstartingFactor = s.warmstarting_factor;
  if (s.articulated_warmstarting) info.m_solverMode |= SOLVER_USE_ARTICULATED_WARMSTARTING;
  if (!s.implicit_cone_friction) info.m_solverMode |= SOLVER_DISABLE_IMPLICIT_CONE_FRICTION;

  auto& plane =
      shapes.emplace_back(std::make_unique<btStaticPlaneShape>(to_bt(ground_normal(settings)), 0));
  ground_motion_state = std::make_unique<btDefaultMotionState>();
  btRigidBody::btRigidBodyConstructionInfo ground_info(0.0, ground_motion_state.get(), plane.get());
  ground = InWorld<btRigidBody>(new btRigidBody(ground_info), RemoveFromWorld{world.get()});
  ground->setFriction(settings.ground_friction);
  // Only robot-ground pairs are generated; the robot's links never collide with each other.
  world->addRigidBody(ground.get(), btBroadphaseProxy::StaticFilter,
                      btBroadphaseProxy::DefaultFilter);
}

namespace {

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

}  // namespace

int BulletWorld::Impl::driven_link(int joint) const {
  // A moving joint's child always owns its body; only rigid joints' children are merged.
  if (!model->joint(joint).movable() || locked_angles[static_cast<std::size_t>(joint)]) return -1;
  return bullet_link[static_cast<std::size_t>(model->joint(joint).child_link)];
}

void BulletWorld::Impl::assign_bodies() {
  const RobotModel& m = *model;
  const auto link_count = static_cast<std::size_t>(m.link_count());
  owner.assign(link_count, 0);
  in_owner.assign(link_count, Eigen::Isometry3d::Identity());
  bullet_link.assign(link_count, -1);
  for (int l = 0; l < m.link_count(); ++l) {
    const auto index = static_cast<std::size_t>(l);
    owner[index] = l;
    const int j = m.link(l).parent_joint;
    if (j < 0) {
      bodies.push_back(l);
      continue;
    }
    const Joint& joint = m.joint(j);
    const bool rigid = !joint.movable() || locked_angles[static_cast<std::size_t>(j)];
    if (settings.merge_rigid_links && rigid) {
      const auto parent = static_cast<std::size_t>(joint.parent_link);
      const double angle = locked_angles[static_cast<std::size_t>(j)].value_or(0.0);
      owner[index] = owner[parent];
      in_owner[index] = in_owner[parent] * joint.origin * joint_motion(joint, angle);
    } else {
      bullet_link[index] = static_cast<int>(bodies.size()) - 1;
      bodies.push_back(l);
    }
  }
  body_parts.assign(bodies.size(), {});
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    for (int l = 0; l < m.link_count(); ++l) {
      if (owner[static_cast<std::size_t>(l)] == bodies[b]) body_parts[b].push_back(l);
    }
  }
  mass_frames.assign(link_count, MassFrame{});
  body_masses.assign(link_count, 0.0);
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const int o = bodies[b];
    const std::vector<int>& parts = body_parts[b];
    const Inertial inertial =
        parts.size() == 1 ? m.link(o).inertial : combined_inertial(m, parts, in_owner);
    mass_frames[static_cast<std::size_t>(o)] = mass_frame(inertial);
    body_masses[static_cast<std::size_t>(o)] = inertial.mass;
  }
}

void BulletWorld::Impl::build_body(const InitialState& initial) {
  const RobotModel& m = *model;
  const int joint_count = m.joint_count();
  locked_angles.assign(static_cast<std::size_t>(joint_count), std::nullopt);
  for (int joint : settings.frozen_joints) {
    if (joint < 0 || joint >= joint_count) throw std::out_of_range("frozen joint index");
    if (m.joint(joint).movable()) {
      locked_angles[static_cast<std::size_t>(joint)] =
          initial.joint_positions[static_cast<std::size_t>(joint)];
    }
  }
  assign_bodies();

  const MassFrame& root = mass_frames.front();
  body = InWorld<btMultiBody>(
      new btMultiBody(static_cast<int>(bodies.size()) - 1, body_masses.front(),
                      to_bt(root.principal_inertia), /*fixedBase=*/false, /*canSleep=*/false),
      RemoveFromWorld{world.get()});
  for (std::size_t b = 1; b < bodies.size(); ++b) {
    const int link = bodies[b];
    const int j = m.link(link).parent_joint;
    const Joint& joint = m.joint(j);
    const auto index = static_cast<std::size_t>(j);
    const int parent_link = owner[static_cast<std::size_t>(joint.parent_link)];
    const MassFrame& parent = mass_frames[static_cast<std::size_t>(parent_link)];
    const MassFrame& child = mass_frames[static_cast<std::size_t>(link)];
    const double mass = body_masses[static_cast<std::size_t>(link)];
    const btVector3 inertia = to_bt(child.principal_inertia);
    const int bullet_index = bullet_link[static_cast<std::size_t>(link)];
    const int parent_index = bullet_link[static_cast<std::size_t>(parent_link)];

    Eigen::Isometry3d parent_to_joint = joint.origin;
    if (merged(joint.parent_link)) {
      parent_to_joint = in_owner[static_cast<std::size_t>(joint.parent_link)] * parent_to_joint;
    }
    if (locked_angles[index]) {
      parent_to_joint = parent_to_joint * joint_motion(joint, *locked_angles[index]);
    }
    // The recipe of Bullet's URDF importer: joint frame seen from the parent COM frame, and
    // the child link frame seen from the child COM frame.
    const btTransform offset_in_parent = to_bt(parent.com_in_link.inverse() * parent_to_joint);
    const btTransform offset_in_child = to_bt(child.com_in_link.inverse());
    const btQuaternion parent_rot_to_this =
        offset_in_child.getRotation() * offset_in_parent.inverse().getRotation();
    const btVector3 axis_in_child = quatRotate(offset_in_child.getRotation(), to_bt(joint.axis));

    if (!joint.movable() || locked_angles[index]) {
      body->setupFixed(bullet_index, mass, inertia, parent_index, parent_rot_to_this,
                       offset_in_parent.getOrigin(), -offset_in_child.getOrigin());
    } else if (joint.type == JointType::prismatic) {
      body->setupPrismatic(bullet_index, mass, inertia, parent_index, parent_rot_to_this,
                           axis_in_child, offset_in_parent.getOrigin(),
                           -offset_in_child.getOrigin(), true);
    } else {
      body->setupRevolute(bullet_index, mass, inertia, parent_index, parent_rot_to_this,
                          axis_in_child, offset_in_parent.getOrigin(), -offset_in_child.getOrigin(),
                          true);
    }
  }
  // Self-collision is off. The gaits evolved here keep the ankles at the hips' lateral
  // spacing (8.6 cm for 5 cm wide legs) and swing the arms beside the torso, so limb-limb
  // contact does not arise; neighbouring links, which do touch at a deeply bent knee, would
  // need pair filtering; and every robot-robot pair would add narrow-phase work per step.
  body->setHasSelfCollision(false);
  body->finalizeMultiDof();

  const std::vector<double>& positions = initial.joint_positions;
  const Eigen::Isometry3d pelvis = initial_pelvis_pose(m, settings, initial);
  body->setBaseWorldTransform(to_bt(pelvis * root.com_in_link));
  for (int j = 0; j < joint_count; ++j) {
    const int link = driven_link(j);
    if (link >= 0) body->setJointPos(link, positions[static_cast<std::size_t>(j)]);
  }
}

std::unique_ptr<btCompoundShape> BulletWorld::Impl::compound_shape(
    std::size_t b, const std::array<int, 2>& foot_links, std::array<bool, 2>& foot) {
  const RobotModel& m = *model;
  const int o = bodies[b];
  const std::vector<int>& parts = body_parts[b];
  // The owner's shapes come first and in URDF order, so a contact's child index is the
  // collision index of the owner's link (the feet's FSR pads are found that way).
  int shape_count = 0;
  for (int l : parts) shape_count += static_cast<int>(m.link(l).collisions.size());
  auto compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false, shape_count);
  const Eigen::Isometry3d link_in_com =
      mass_frames[static_cast<std::size_t>(o)].com_in_link.inverse();
  for (int l : parts) {
    for (std::size_t s = 0; s < 2; ++s) {
      if (l != foot_links[s]) continue;
      foot[s] = true;
      pad_of_child[s].assign(
          static_cast<std::size_t>(compound->getNumChildShapes()) + m.link(l).collisions.size(),
          -1);
      for (int pad = 0; pad < kPadCount; ++pad) {
        const int index = m.foot(kSides[s]).pads[static_cast<std::size_t>(pad)].collision_index;
        pad_of_child[s][static_cast<std::size_t>(compound->getNumChildShapes() + index)] = pad;
      }
    }
    for (const CollisionShape& shape : m.link(l).collisions) {
      auto& child = shapes.emplace_back(make_shape(shape.geometry));
      const Eigen::Isometry3d shape_in_com =
          merged(l) ? link_in_com * in_owner[static_cast<std::size_t>(l)] * shape.origin
                    : link_in_com * shape.origin;
      compound->addChildShape(to_bt(shape_in_com), child.get());
    }
  }
  return compound;
}

void BulletWorld::Impl::add_colliders() {
  const RobotModel& m = *model;
  std::array<int, 2> foot_links{};
  for (Side side : kSides) {
    const auto s = static_cast<std::size_t>(side);
    foot_links[s] = m.foot(side).link;
    foot_bullet_links[s] =
        bullet_link[static_cast<std::size_t>(owner[static_cast<std::size_t>(foot_links[s])])];
  }

  std::vector<bool> has_geometry;
  std::vector<bool> is_foot;
  // Every body gets a collider, even one without collision geometry: Bullet assigns a
  // joint motor or limit to the simulation island of its links' colliders, and a constraint
  // between two links that have none belongs to no island and is silently never solved
  // (the hip roll joints, between two housings, would be free). Geometry-less colliders
  // are added with an empty collision mask, so they never make a contact pair.
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    std::array<bool, 2> foot{};
    std::unique_ptr<btCompoundShape> compound = compound_shape(b, foot_links, foot);
    const int shape_count = compound->getNumChildShapes();
    const int o = bodies[b];
    const int index = bullet_link[static_cast<std::size_t>(o)];
    auto collider = InWorld<btMultiBodyLinkCollider>(new btMultiBodyLinkCollider(body.get(), index),
                                                     RemoveFromWorld{world.get()});
    collider->setCollisionShape(compound.get());
    // The contact's friction is the product of both objects' coefficients; the ground carries
    // the configured one.
    collider->setFriction(1.0);
    if ((foot[0] || foot[1]) && settings.foot_contact) {
      collider->setContactStiffnessAndDamping(settings.foot_contact->stiffness,
                                              settings.foot_contact->damping);
    }
    if (index < 0) {
      body->setBaseCollider(collider.get());
    } else {
      body->getLink(index).m_collider = collider.get();
    }
    has_geometry.push_back(shape_count > 0);
    is_foot.push_back(foot[0] || foot[1]);
    shapes.push_back(std::move(compound));
    colliders.push_back(std::move(collider));
  }

  btAlignedObjectArray<btQuaternion> scratch_rotations;
  btAlignedObjectArray<btVector3> scratch_vectors;
  body->forwardKinematics(scratch_rotations, scratch_vectors);
  body->updateCollisionObjectWorldTransforms(scratch_rotations, scratch_vectors);
  for (std::size_t b = 0; b < colliders.size(); ++b) {
    const bool touches_ground = has_geometry[b] && (settings.body_contact || is_foot[b]);
    world->addCollisionObject(colliders[b].get(), btBroadphaseProxy::DefaultFilter,
                              touches_ground ? btBroadphaseProxy::StaticFilter : 0);
  }
  world->addMultiBody(body.get());
}

void BulletWorld::Impl::add_constraints(const InitialState& initial) {
  const RobotModel& m = *model;
  const double dt = settings.solver.time_step;
  motors.assign(static_cast<std::size_t>(m.joint_count()), nullptr);
  for (int j = 0; j < m.joint_count(); ++j) {
    const Joint& joint = m.joint(j);
    const int link = driven_link(j);
    if (link < 0) continue;
    if (joint.has_limits()) {
      auto& limit = constraints.emplace_back(
          new btMultiBodyJointLimitConstraint(body.get(), link, joint.lower, joint.upper),
          RemoveFromWorld{world.get()});
      world->addMultiBodyConstraint(limit.get());
    }
    const ServoGains& gains =
        joint.group == JointGroup::leg ? settings.leg_servo : settings.upper_body_servo;
    auto& owned = constraints.emplace_back(
        new btMultiBodyJointMotor(body.get(), link, 0, 0.0, joint.effort * dt),
        RemoveFromWorld{world.get()});
    auto* motor = static_cast<btMultiBodyJointMotor*>(owned.get());
    motor->setPositionTarget(initial.joint_positions[static_cast<std::size_t>(j)],
                             gains.bandwidth * dt);
    motor->setVelocityTarget(0.0, gains.velocity_gain);
    motor->setRhsClamp(joint.velocity);
    world->addMultiBodyConstraint(motor);
    motors[static_cast<std::size_t>(j)] = motor;
  }
}

void BulletWorld::Impl::collect_pad_forces() {
  for (auto& foot : pad_forces) foot.fill(0.0);
  const double inverse_dt = 1.0 / settings.solver.time_step;
  const int manifold_count = dispatcher->getNumManifolds();
  for (int i = 0; i < manifold_count; ++i) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(i);
    for (int which = 0; which < 2; ++which) {
      const auto* collider =
          btMultiBodyLinkCollider::upcast(which == 0 ? manifold->getBody0() : manifold->getBody1());
      if (collider == nullptr) continue;
      for (std::size_t s = 0; s < 2; ++s) {
        if (collider->m_link != foot_bullet_links[s]) continue;
        for (int p = 0; p < manifold->getNumContacts(); ++p) {
          const btManifoldPoint& point = manifold->getContactPoint(p);
          const int child = which == 0 ? point.m_index0 : point.m_index1;
          if (child < 0 || child >= static_cast<int>(pad_of_child[s].size())) continue;
          const int pad = pad_of_child[s][static_cast<std::size_t>(child)];
          if (pad >= 0) {
            pad_forces[s][static_cast<std::size_t>(pad)] += point.getAppliedImpulse() * inverse_dt;
          }
        }
      }
    }
  }
  low_pass_pad_forces(pad_forces, settings.fsr_filter_time_constant, settings.solver.time_step,
                      filtered_pad_forces);
}

BulletWorld::BulletWorld(std::shared_ptr<const RobotModel> model, const WorldSettings& settings,
                         const InitialState& initial)
    : impl_(std::make_unique<Impl>()) {
  if (settings.solver.iterations < 1) {
    throw std::invalid_argument("World: solver iterations must be positive");
  }
  impl_->model = std::move(model);
  impl_->settings = settings;
  impl_->configure_world();
  impl_->build_body(initial);
  impl_->add_colliders();
  impl_->add_constraints(initial);
}

BulletWorld::~BulletWorld() = default;

const RobotModel& BulletWorld::model() const {
  return *impl_->model;
}
const WorldSettings& BulletWorld::settings() const {
  return impl_->settings;
}

void BulletWorld::set_joint_target(int joint, double position) {
  if (!std::isfinite(position)) {
    throw std::invalid_argument("joint '" + impl_->model->joint(joint).name +
                                "': target is not finite");
  }
  btMultiBodyJointMotor* motor = impl_->motors.at(static_cast<std::size_t>(joint));
  if (motor == nullptr) return;
  const Joint& model_joint = impl_->model->joint(joint);
  // A target beyond a limit would only make the motor push against the limit constraint.
  const double target = std::clamp(position, model_joint.lower, model_joint.upper);
  const ServoGains& gains = model_joint.group == JointGroup::leg ? impl_->settings.leg_servo
                                                                 : impl_->settings.upper_body_servo;
  motor->setPositionTarget(target, gains.bandwidth * impl_->settings.solver.time_step);
}

void BulletWorld::push_base(const Eigen::Vector3d& force) {
  impl_->body->addBaseForce(btVector3(force.x(), force.y(), force.z()));
}

void BulletWorld::step() {
  const double dt = impl_->settings.solver.time_step;
  impl_->world->stepSimulation(dt, 0, dt);
  ++impl_->steps;
  impl_->collect_pad_forces();
}

std::int64_t BulletWorld::step_count() const {
  return impl_->steps;
}
BaseState BulletWorld::base_state() const {
  const btMultiBody& body = *impl_->body;
  const Eigen::Isometry3d pelvis =
      to_eigen(body.getBaseWorldTransform()) * impl_->mass_frames.front().com_in_link.inverse();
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
  state.linear_velocity = to_eigen(body.getBaseVel());
  state.angular_velocity = to_eigen(body.getBaseOmega());
  return state;
}

Eigen::Isometry3d BulletWorld::link_pose(int link) const {
  const btMultiBody& body = *impl_->body;
  const int owner = impl_->owner.at(static_cast<std::size_t>(link));
  const auto owner_index = static_cast<std::size_t>(owner);
  const Eigen::Isometry3d link_in_com = impl_->mass_frames[owner_index].com_in_link.inverse();
  const int index = impl_->bullet_link[owner_index];
  Eigen::Isometry3d owner_pose;
  if (index < 0) {
    owner_pose = to_eigen(body.getBaseWorldTransform()) * link_in_com;
  } else {
    btTransform com_in_world;
    com_in_world.setBasis(body.localFrameToWorld(index, btMatrix3x3::getIdentity()));
    com_in_world.setOrigin(body.localPosToWorld(index, btVector3(0, 0, 0)));
    owner_pose = to_eigen(com_in_world) * link_in_com;
  }
  if (!impl_->merged(link)) return owner_pose;
  return owner_pose * impl_->in_owner[static_cast<std::size_t>(link)];
}

double BulletWorld::joint_position(int joint) const {
  const auto index = static_cast<std::size_t>(joint);
  if (const std::optional<double>& locked = impl_->locked_angles.at(index)) return *locked;
  const int link = impl_->driven_link(joint);
  return link < 0 ? 0.0 : impl_->body->getJointPos(link);
}

double BulletWorld::joint_velocity(int joint) const {
  const auto index = static_cast<std::size_t>(joint);
  if (impl_->locked_angles.at(index)) return 0.0;
  const int link = impl_->driven_link(joint);
  return link < 0 ? 0.0 : impl_->body->getJointVel(link);
}

const PadForces& BulletWorld::pad_forces() const {
  return impl_->pad_forces;
}
const PadForces& BulletWorld::filtered_pad_forces() const {
  return impl_->filtered_pad_forces;
}

std::unique_ptr<World> make_bullet_world(std::shared_ptr<const RobotModel> model,
                                         const WorldSettings& settings,
                                         const InitialState& initial) {
  return std::make_unique<BulletWorld>(std::move(model), settings, initial);
}

}  // namespace evocpg::sim

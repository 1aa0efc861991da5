#pragma once

#include <optional>

namespace evocpg::sim {

// Soft contact for the FSR pads: rigid pads are statically indeterminate (the load jumps
// between diagonal pads), a damped spring under each pad spreads it the way the foam of a
// real sensor does. Heavy damping matters: lightly damped soft feet make the robot rock.
struct SoftContact {
  double stiffness = 3e4;  // N/m per contact point
  double damping = 1e3;    // N s/m per contact point
};

// What only the Bullet engine reads. WorldSettings::time_step and gravity, the servo
// bandwidths, the friction, the slope, the FSR filter, the frozen joints and body_contact are
// shared with MuJoCo. The defaults are Bullet's own behaviour, which every result before the
// walk's cheaper physics was computed with; the walk's config defaults (sim.*) switch the
// cheaper options on (see experiments/README.md, "The walk in Bullet").
struct BulletSettings {
  // The sequential-impulse sweep count dominates the cost of a step; 20 holds the pose and
  // the contact forces (see benchmarks/bench_physics.cpp for what 10 and 50 give).
  int iterations = 20;
  double contact_erp = 0.2;           // fraction of a rigid contact's penetration removed per step
  double friction_erp = 0.2;          // same for the friction anchors
  double joint_erp = 0.2;             // same for joint-limit violations
  double linear_slop = 1e-5;          // m of penetration tolerated before it is corrected
  double warmstarting_factor = 0.85;  // share of last step's impulses the solver starts from
  // Start the multibody rows (motors, limits, multibody contacts) from last step's impulses
  // too, not only the rigid-body rows: a walk is a slow motion, so last step's answer is most
  // of this one's and the solver needs fewer iterations to converge.
  bool articulated_warmstarting = false;  // Bullet's own; the walk's config (true) is cheaper
  // Bullet's default couples the two friction directions of a contact into one cone row per
  // iteration (with an atan2 and a sincos each); false solves them as two independent
  // box-limited rows, which costs less and leaves the walk's pad forces unchanged.
  bool implicit_cone_friction = true;  // Bullet's own; the walk's config (false) is cheaper
  // Build the links behind frozen and fixed joints as part of their parent's body (summed
  // mass, parallel-axis inertia, one compound collider): a rigid joint costs the solver as
  // much per pass over the links as a moving one. Link poses and joint readings stay those of
  // the model's links and joints.
  bool merge_rigid_links = false;  // Bullet's URDF importer's; the walk's config (true) is cheaper
  std::optional<SoftContact> foot_contact = SoftContact{};  // nullopt: rigid pads
};

}  // namespace evocpg::sim

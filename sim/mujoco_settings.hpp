#pragma once

#include <array>

namespace evocpg::sim {

// What only the MuJoCo engine reads (see experiments/README.md, "Two engines", for the
// experiments behind each default). WorldSettings::time_step and gravity, the servo
// bandwidths, the friction, the slope, the FSR filter, the frozen joints and body_contact are
// shared with Bullet.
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

}  // namespace evocpg::sim

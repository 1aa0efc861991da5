#include "objectives/walk_spec.hpp"

#include <stdexcept>
#include <string>

#include "core/config/config_error.hpp"
#include "core/config/key_declarations.hpp"
#include "core/config/section_table.hpp"

namespace evocpg {

namespace {

using sim::MujocoSettings;
using Table = config::SectionTable<WalkSpec>;

void declare_network_and_gait(Table& t) {
  using namespace config::declare;
  // Matsuoka network, eqs 1-3 and Tables I-II.
  t.real(
      "cpg.tau", [](auto& s) -> auto& { return s.cpg.tau; }, above(0), {}, "s",
      "Time constant tau of eq 1; the paper's A_tau.");
  t.real(
      "cpg.tau_ratio", [](auto& s) -> auto& { return s.cpg.tau_ratio; }, above(0), at_most(1), "",
      "tau/tau' (paper: 1/2).");
  t.real(
      "cpg.beta", [](auto& s) -> auto& { return s.cpg.beta; }, above(0), {}, "",
      "Self-inhibition weight beta of eq 1.");
  t.real(
      "cpg.u0", [](auto& s) -> auto& { return s.cpg.u0; }, above(0), {}, "",
      "Tonic input u0 of eq 1 (sets the amplitude).");
  t.real(
      "cpg.w1", [](auto& s) -> auto& { return s.cpg.w1; }, {}, {}, "",
      "Free connecting weight w1 of Table I.");
  t.real(
      "cpg.w2", [](auto& s) -> auto& { return s.cpg.w2; }, {}, {}, "",
      "Free connecting weight w2 of Table I.");
  t.real(
      "cpg.dt", [](auto& s) -> auto& { return s.walk.control_period; }, at_least(kMinStep),
      at_most(0.1), "s", "Fixed RK4 step of eqs 1-2.");

  // Gait generator, eqs 4-10 and 13-16. The paper gives A_x, A_y, A_z in cm.
  t.real(
      "gait.zc", [](auto& s) -> auto& { return s.gait.zc; }, above(0), {}, "m",
      "Offset Z_c: pelvis-to-ankle height.");
  t.real(
      "gait.ax", [](auto& s) -> auto& { return s.gait.ax; }, at_least(0), {}, "m",
      "Sagittal amplitude A_x (eqs 6-7, 15-16).");
  t.real(
      "gait.ay", [](auto& s) -> auto& { return s.gait.ay; }, at_least(0), {}, "m",
      "Lateral amplitude A_y (eq 8).");
  t.real(
      "gait.az", [](auto& s) -> auto& { return s.gait.az; }, at_least(0), {}, "m",
      "Vertical amplitude A_z (eqs 4-5, 13-14).");
  t.real(
      "gait.a_theta", [](auto& s) -> auto& { return s.gait.a_theta; }, at_least(0), {}, "rad",
      "Shoulder pitch amplitude A_theta (eqs 9-10).");
  t.real(
       "gait.uz", [](auto& s) -> auto& { return s.gait.uz; }, at_least(0), {}, "",
       "Double-support band u_z of eqs 13-14: double support while |y1-y2| < u_z.")
      .config_default(0.0,
                      "a config starts from the paper's gait (u_z = 0), GaitParams from its "
                      "lengthened double support (0.4)");
  t.nullable_real(
      "gait.ux", [](auto& s) -> auto& { return s.gait.ux; }, at_least(0), {}, "",
      "Band u_x of eqs 15-16; null means equal to gait.uz.");
}

void declare_feedback_and_f1(Table& t) {
  using namespace config::declare;
  // Sensory feedback, eqs 17-22.
  t.boolean(
      "feedback.enabled", [](auto& s) -> auto& { return s.walk.feedback_enabled; },
      "Feed the FSR signals into eq 1 (eqs 17-22).");
  t.real(
      "feedback.k1", [](auto& s) -> auto& { return s.walk.gains.k1; }, {}, {}, "1/N",
      "Gain of S_v in feed_1 (eq 17).");
  t.real(
      "feedback.k2", [](auto& s) -> auto& { return s.walk.gains.k2; }, {}, {}, "1/N",
      "Gain of S_l in feed_1 (eq 17).");
  t.real(
      "feedback.k3", [](auto& s) -> auto& { return s.walk.gains.k3; }, {}, {}, "1/N",
      "Gain of S_s in feed_3 (eq 19).");
  t.real(
      "feedback.k4", [](auto& s) -> auto& { return s.walk.gains.k4; }, {}, {}, "1/N",
      "Gain of S_v in feed_5 (eq 21).");
  t.real(
      "feedback.k5", [](auto& s) -> auto& { return s.walk.gains.k5; }, {}, {}, "1/N",
      "Gain of S_l in feed_5 (eq 21).");
  t.real(
      "feedback.mass", [](auto& s) -> auto& { return s.walk.mass; }, above(0), {}, "kg",
      "Robot mass m in S_v = F_L + F_R - m g.");

  // f1, eq 23.
  t.real(
      "f1.kp", [](auto& s) -> auto& { return s.f1.kp; }, at_least(0), {}, "1/s",
      "Weight k_p of the phase term (paper: 5).");
  t.real(
      "f1.ka", [](auto& s) -> auto& { return s.f1.ka; }, at_least(0), {}, "",
      "Weight k_a of the amplitude terms.");
  t.real(
      "f1.duration", [](auto& s) -> auto& { return s.f1.duration; }, above(0), at_most(kMaxF1Time),
      "tau", "Simulated time of the free-running network, in units of tau.");
  t.real(
      "f1.transient", [](auto& s) -> auto& { return s.f1.transient; }, at_least(0),
      at_most(kMaxF1Time), "tau",
      "Time discarded before measuring, so the Table II start has reached the limit "
      "cycle.");
  t.real(
      "f1.dt", [](auto& s) -> auto& { return s.f1.dt; }, at_least(kMinStep), at_most(0.1), "tau",
      "RK4 step of the f1 rollout.");
  t.boolean(
      "f1.mirrored_half", [](auto& s) -> auto& { return s.f1.mirrored_half; },
      "Integrate the four-neuron reduction of the free-running CPG (neuron i + 4 "
      "follows neuron i without feed); false integrates all eight neurons.");
  t.real(
      "f1.penalty", [](auto& s) -> auto& { return s.f1.penalty; }, {}, {}, "",
      "Fitness of a network that does not oscillate.");
}

void declare_physics(Table& t) {
  using namespace config::declare;
  // The robot in headless physics (f2 and its trace): Bullet, or MuJoCo with sim.engine.
  // The keys whose doc says "Bullet:" are Bullet's alone; MuJoCo's own are mujoco.*.
  t.declared(
      text("sim.model", "", "URDF of the robot; empty is the built-in HSR-IX (sim/models)."));
  t.real(
      "sim.dt", [](auto& s) -> auto& { return s.walk.world.time_step; }, at_least(kMinStep),
      at_most(0.01), "s", "Physics step.");
  t.integer(
      "sim.iterations", [](auto& s) -> auto& { return s.walk.world.bullet.iterations; },
      at_least(1), at_most(10000),
      "Bullet: constraint-solver iterations per step (see experiments/README.md for the "
      "convergence study behind 20).");
  t.boolean(
       "sim.articulated_warmstarting",
       [](auto& s) -> auto& { return s.walk.world.bullet.articulated_warmstarting; },
       "Bullet: start the solver's motor, limit and contact rows of the robot from last step's "
       "impulses (Bullet's SOLVER_USE_ARTICULATED_WARMSTARTING).")
      .config_default(true,
                      "a bare World keeps Bullet's own default; the walk was measured with it on");
  t.boolean(
       "sim.implicit_cone_friction",
       [](auto& s) -> auto& { return s.walk.world.bullet.implicit_cone_friction; },
       "Bullet: solve each contact's two friction directions as one cone row (its default) "
       "instead of two independent rows.")
      .config_default(false, "a bare World keeps Bullet's own default; the walk solves two rows");
  t.boolean(
       "sim.merge_rigid_links",
       [](auto& s) -> auto& { return s.walk.world.bullet.merge_rigid_links; },
       "Bullet: build links behind frozen and fixed joints into their parent's body (one mass, "
       "one compound collider).")
      .config_default(true, "a bare World builds every URDF link, as the URDF has it");
  t.boolean(
       "sim.body_contact", [](auto& s) -> auto& { return s.walk.world.body_contact; },
       "Links other than the feet collide with the ground (false: only the FSR feet do).")
      .config_default(false, "a bare World collides every link; the walk lets only the feet touch");
  t.boolean(
      "sim.soft_contact", [](auto& s) -> auto& { return s.soft_contact; },
      "Bullet: damped-spring contact under the FSR pads (rigid pads when false).");
  t.real(
      "sim.contact_stiffness", [](auto& s) -> auto& { return s.contact.stiffness; }, above(0), {},
      "N/m", "Bullet: pad contact stiffness.");
  t.real(
      "sim.contact_damping", [](auto& s) -> auto& { return s.contact.damping; }, above(0), {},
      "N s/m", "Bullet: pad contact damping.");
  t.real(
      "sim.friction", [](auto& s) -> auto& { return s.walk.world.ground_friction; }, at_least(0),
      {}, "", "Coulomb friction with the ground.");
  t.real(
      "sim.leg_bandwidth", [](auto& s) -> auto& { return s.walk.world.leg_servo.bandwidth; },
      above(0), {}, "1/s", "Position bandwidth of the leg servos (harmonic drives).");
  t.real(
      "sim.arm_bandwidth", [](auto& s) -> auto& { return s.walk.world.upper_body_servo.bandwidth; },
      above(0), {}, "1/s", "Position bandwidth of the upper-body servos (RC servos).");
  t.real(
      "sim.fsr_filter", [](auto& s) -> auto& { return s.walk.world.fsr_filter_time_constant; },
      at_least(0), {}, "s",
      "Time constant of the FSR low-pass (a real sensor's RC filter); 0 disables.");
  t.real(
      "sim.ground_slope", [](auto& s) -> auto& { return s.walk.world.ground_slope; }, above(-0.5),
      below(0.5), "rad",
      "Slope of the ground along sim.ground_slope_direction (positive: uphill).");
  t.real(
      "sim.ground_slope_direction",
      [](auto& s) -> auto& { return s.walk.world.ground_slope_direction; }, at_least(-7.0),
      at_most(7.0), "rad",
      "Direction the ground rises towards, from the walking direction towards the "
      "robot's left (0: uphill ahead, pi: downhill ahead).");
  t.boolean(
      "sim.freeze_upper_body", [](auto& s) -> auto& { return s.walk.freeze_upper_body; },
      "Build the upper-body joints the gait never moves (all but the shoulder "
      "pitches) as rigid.");
}

void declare_mujoco(Table& t) {
  using namespace config::declare;
  // The second engine (sim.engine: mujoco); see experiments/README.md, "Two engines".
  // Added after runs were stored: at their defaults they leave a config's hash as it was.
  t.choice<sim::Engine>(
       "sim.engine", [](auto& s) -> auto& { return s.walk.world.engine; },
       {{"bullet", sim::Engine::bullet}, {"mujoco", sim::Engine::mujoco}},
       "Physics engine of the walk: Bullet (validated) or MuJoCo.")
      .added_later();
  t.choice<MujocoSettings::Integrator>(
       "mujoco.integrator", [](auto& s) -> auto& { return s.walk.world.mujoco.integrator; },
       {{"euler", MujocoSettings::Integrator::euler},
        {"implicit", MujocoSettings::Integrator::implicit}},
       "MuJoCo integrator: semi-implicit Euler (joint damping implicit) or "
       "implicit in velocity.")
      .added_later();
  t.choice<MujocoSettings::Solver>(
       "mujoco.solver", [](auto& s) -> auto& { return s.walk.world.mujoco.solver; },
       {{"newton", MujocoSettings::Solver::newton},
        {"cg", MujocoSettings::Solver::cg},
        {"pgs", MujocoSettings::Solver::pgs}},
       "MuJoCo constraint solver.")
      .added_later();
  t.choice<bool>(
       "mujoco.cone", [](auto& s) -> auto& { return s.walk.world.mujoco.elliptic_cone; },
       {{"pyramidal", false}, {"elliptic", true}}, "MuJoCo friction cone.")
      .added_later();
  t.integer(
       "mujoco.condim", [](auto& s) -> auto& { return s.walk.world.mujoco.condim; }, at_least(1),
       at_most(6),
       "Contact dimensionality: 1 frictionless, 3 sliding friction, 4 + "
       "torsional, 6 + rolling.")
      .added_later();
  t.integer(
       "mujoco.iterations", [](auto& s) -> auto& { return s.walk.world.mujoco.iterations; },
       at_least(1), at_most(1000), "MuJoCo constraint-solver iterations per step (at most).")
      .added_later();
  t.real(
       "mujoco.tolerance", [](auto& s) -> auto& { return s.walk.world.mujoco.tolerance; },
       at_least(0), below(1), "",
       "MuJoCo solver tolerance (relative improvement at which it stops).")
      .added_later();
}

// MuJoCo's pad contacts (solref, solimp) and servos.
void declare_mujoco_contact(Table& t) {
  using namespace config::declare;
  t.real(
       "mujoco.contact_time_constant",
       [](auto& s) -> auto& { return s.walk.world.mujoco.contact_time_constant; }, above(0),
       at_most(1), "s", "solref[0] of the pad contacts: time constant of their spring-damper.")
      .added_later();
  t.real(
       "mujoco.contact_damping_ratio",
       [](auto& s) -> auto& { return s.walk.world.mujoco.contact_damping_ratio; }, above(0), {}, "",
       "solref[1] of the pad contacts: damping ratio (1: critical).")
      .added_later();
  t.real(
       "mujoco.impedance_d0",
       [](auto& s) -> auto& { return s.walk.world.mujoco.contact_impedance[0]; }, above(0),
       below(1), "", "solimp[0] of the pad contacts: impedance at zero penetration.")
      .added_later();
  t.real(
       "mujoco.impedance_dwidth",
       [](auto& s) -> auto& { return s.walk.world.mujoco.contact_impedance[1]; }, above(0),
       below(1), "", "solimp[1] of the pad contacts: impedance at impedance_width.")
      .added_later();
  t.real(
       "mujoco.impedance_width",
       [](auto& s) -> auto& { return s.walk.world.mujoco.contact_impedance[2]; }, above(0), {}, "m",
       "solimp[2] of the pad contacts: penetration over which it changes.")
      .added_later();
  t.real(
       "mujoco.impratio", [](auto& s) -> auto& { return s.walk.world.mujoco.impratio; }, above(0),
       {}, "", "Frictional-to-normal constraint impedance ratio.")
      .added_later();
  t.real(
       "mujoco.leg_servo_damping",
       [](auto& s) -> auto& { return s.walk.world.mujoco.leg_servo_damping; }, above(0), {},
       "N m s/rad",
       "Gain kv of the leg servos' velocity loop (force = kv (commanded - "
       "actual velocity), within the URDF effort).")
      .added_later();
  t.real(
       "mujoco.arm_servo_damping",
       [](auto& s) -> auto& { return s.walk.world.mujoco.upper_body_servo_damping; }, above(0), {},
       "N m s/rad", "Gain kv of the upper-body servos' velocity loop.")
      .added_later();
  t.real(
       "mujoco.armature", [](auto& s) -> auto& { return s.walk.world.mujoco.armature; },
       at_least(0), {}, "kg m^2", "Rotor inertia added to every driven joint.")
      .added_later();
}

void declare_walk_and_f2(Table& t) {
  using namespace config::declare;
  // The walk that f2 scores (eq 24).
  t.real(
      "walk.duration", [](auto& s) -> auto& { return s.walk.duration; }, above(0), at_most(kOneDay),
      "s", "Walking time after the settle.");
  t.real(
      "walk.settle", [](auto& s) -> auto& { return s.walk.settle; }, at_least(0), at_most(kOneDay),
      "s", "Time holding the CPG's t = 0 pose before the CPG starts.");
  t.real(
      "walk.ramp", [](auto& s) -> auto& { return s.walk.ramp; }, at_least(0), {}, "s",
      "Time over which the gait's excursions grow from 0 to full size; 0 starts at "
      "full size.");
  t.real(
      "walk.push_time", [](auto& s) -> auto& { return s.push.time; }, at_least(0), {}, "s",
      "When a lateral push starts, after the CPG starts (with walk.push_impulse).");
  t.real(
      "walk.push_impulse", [](auto& s) -> auto& { return s.push.impulse; }, {}, {}, "N s",
      "Impulse of a lateral push on the pelvis, towards the robot's left; 0: none.");
  t.real(
      "walk.push_duration", [](auto& s) -> auto& { return s.push.duration; }, above(0), {}, "s",
      "Time the push is spread over.");
  t.real(
      "walk.sample_period", [](auto& s) -> auto& { return s.walk.sample_period; }, above(0),
      at_most(kOneDay), "s", "Sampling period of the |pitch| and |roll| sums of eq 24.");
  t.real(
      "walk.ds_threshold", [](auto& s) -> auto& { return s.walk.ds_load_threshold; }, above(0),
      below(1), "", "A foot carries load above this share of m g (double support: both do).");
  t.real(
      "walk.fall_height", [](auto& s) -> auto& { return s.walk.fall_height; }, above(0), {}, "m",
      "A fall: the pelvis centre below this height (standing: 0.2695 m).");
  t.real(
      "walk.fall_tilt", [](auto& s) -> auto& { return s.walk.fall_tilt; }, above(0), {}, "rad",
      "A fall: the pelvis pitch or roll beyond this (45 degrees).");
  t.real(
      "f2.kp", [](auto& s) -> auto& { return s.walk.kp; }, at_least(0), {}, "1/rad",
      "Weight k_p of the pitch sum (paper: 5).");
  t.real(
      "f2.kr", [](auto& s) -> auto& { return s.walk.kr; }, at_least(0), {}, "1/rad",
      "Weight k_r of the roll sum (paper: 1).");
  t.real(
      "f2.fall_penalty", [](auto& s) -> auto& { return s.walk.fall_penalty; }, at_least(0), {}, "",
      "P of eq 24 for a fall: fall_penalty * (2 - time walked / duration).");
}

// Every key of the spec's sections, bound once to where it goes in WalkSpec. The structs'
// initialisers are the defaults, but for the keys whose config default says it differs.
const Table& walk_table() {
  static const Table table = [] {
    Table t;
    declare_network_and_gait(t);
    declare_feedback_and_f1(t);
    declare_physics(t);
    declare_mujoco(t);
    declare_mujoco_contact(t);
    declare_walk_and_f2(t);
    return t;
  }();
  return table;
}

}  // namespace

std::vector<config::FieldSpec> walk_spec_keys() {
  return walk_table().keys();
}

std::vector<config::CountLimit> walk_spec_count_limits() {
  using namespace config::declare;
  const CountTerm walk_time = sum_of({"walk.settle", "walk.duration"});
  // With no sample, eq 24's sums are 0: a perfect fitness for any walk that stands.
  CountLimit samples = at_most_count("samples of eq 24's sums in a walk",
                                     {sum_of({"walk.duration"}), over("walk.sample_period")}, 0.0);
  samples.max.reset();
  samples.min = 1.0;
  return {
      at_most_count("control steps of a walk", {walk_time, over("cpg.dt")}, kMaxControlSteps),
      at_most_count("physics steps of a walk", {walk_time, over("sim.dt")}, kMaxPhysicsSteps),
      samples,
      at_most_count("steps of the f1 rollout", {sum_of({"f1.duration"}), over("f1.dt")},
                    kMaxStoredSamples),
  };
}

sim::WalkSettings WalkSpec::settings() const {
  sim::WalkSettings settings = walk;
  if (soft_contact) {
    settings.world.bullet.foot_contact = contact;
  } else {
    settings.world.bullet.foot_contact.reset();
  }
  if (push.impulse != 0.0) settings.pushes.push_back(push);
  return settings;
}

WalkSpec compile_walk_spec(const config::Config& config) {
  // The one rule the schema cannot say: which integers MuJoCo takes.
  const auto condim = config.integer("mujoco.condim");
  if (condim != 1 && condim != 3 && condim != 4 && condim != 6) {
    throw config::ConfigError(config.where("mujoco.condim"), "mujoco.condim",
                              "must be 1, 3, 4 or 6, not " + std::to_string(condim));
  }
  return walk_table().decode(config);
}

SpecSetter walk_spec_setter(std::string_view path) {
  return walk_table().setter(path);
}

std::vector<SpecSetter> bind_walk_parameters(const config::Config& config) {
  std::vector<SpecSetter> setters;
  for (const config::OptimizedParameter& parameter : config.parameters()) {
    const SpecSetter set = walk_spec_setter(parameter.spec.name);
    if (!set) {
      throw config::ConfigError(parameter.where, "parameters." + parameter.spec.name,
                                "objective " + config.text("objective") + " does not read " +
                                    parameter.spec.name +
                                    ", so optimising it would change nothing");
    }
    setters.push_back(set);
  }
  return setters;
}

WalkSpec with_values(const WalkSpec& base, const std::vector<SpecSetter>& setters,
                     std::span<const double> values) {
  if (values.size() != setters.size()) {
    throw std::invalid_argument("expected " + std::to_string(setters.size()) + " values, got " +
                                std::to_string(values.size()));
  }
  WalkSpec spec = base;
  for (std::size_t i = 0; i < setters.size(); ++i) setters[i](spec, values[i]);
  return spec;
}

}  // namespace evocpg

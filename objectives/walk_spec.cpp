#include "objectives/walk_spec.hpp"

#include <array>
#include <stdexcept>
#include <string>

#include "core/config/config_error.hpp"
#include "core/config/key_declarations.hpp"

namespace evocpg {

namespace {

struct RealKey {
  std::string_view path;
  SpecSetter set;
};

// Every real-valued key of the spec, with where it goes. compile_walk_spec() reads them
// through this table too, so a key is bound the same way from a file and from an optimiser.
constexpr std::array kRealKeys{
    RealKey{"cpg.tau", [](WalkSpec& s, double v) { s.cpg.tau = v; }},
    RealKey{"cpg.tau_ratio", [](WalkSpec& s, double v) { s.cpg.tau_ratio = v; }},
    RealKey{"cpg.beta", [](WalkSpec& s, double v) { s.cpg.beta = v; }},
    RealKey{"cpg.u0", [](WalkSpec& s, double v) { s.cpg.u0 = v; }},
    RealKey{"cpg.w1", [](WalkSpec& s, double v) { s.cpg.w1 = v; }},
    RealKey{"cpg.w2", [](WalkSpec& s, double v) { s.cpg.w2 = v; }},
    RealKey{"cpg.dt", [](WalkSpec& s, double v) { s.walk.control_period = v; }},
    RealKey{"gait.zc", [](WalkSpec& s, double v) { s.gait.zc = v; }},
    RealKey{"gait.ax", [](WalkSpec& s, double v) { s.gait.ax = v; }},
    RealKey{"gait.ay", [](WalkSpec& s, double v) { s.gait.ay = v; }},
    RealKey{"gait.az", [](WalkSpec& s, double v) { s.gait.az = v; }},
    RealKey{"gait.a_theta", [](WalkSpec& s, double v) { s.gait.a_theta = v; }},
    RealKey{"gait.uz", [](WalkSpec& s, double v) { s.gait.uz = v; }},
    RealKey{"gait.ux", [](WalkSpec& s, double v) { s.gait.ux = v; }},
    RealKey{"feedback.k1", [](WalkSpec& s, double v) { s.walk.gains.k1 = v; }},
    RealKey{"feedback.k2", [](WalkSpec& s, double v) { s.walk.gains.k2 = v; }},
    RealKey{"feedback.k3", [](WalkSpec& s, double v) { s.walk.gains.k3 = v; }},
    RealKey{"feedback.k4", [](WalkSpec& s, double v) { s.walk.gains.k4 = v; }},
    RealKey{"feedback.k5", [](WalkSpec& s, double v) { s.walk.gains.k5 = v; }},
    RealKey{"feedback.mass", [](WalkSpec& s, double v) { s.walk.mass = v; }},
    RealKey{"f1.kp", [](WalkSpec& s, double v) { s.f1.kp = v; }},
    RealKey{"f1.ka", [](WalkSpec& s, double v) { s.f1.ka = v; }},
    RealKey{"f1.duration", [](WalkSpec& s, double v) { s.f1.duration = v; }},
    RealKey{"f1.transient", [](WalkSpec& s, double v) { s.f1.transient = v; }},
    RealKey{"f1.dt", [](WalkSpec& s, double v) { s.f1.dt = v; }},
    RealKey{"f1.penalty", [](WalkSpec& s, double v) { s.f1.penalty = v; }},
    RealKey{"sim.dt", [](WalkSpec& s, double v) { s.walk.world.solver.time_step = v; }},
    RealKey{"sim.contact_stiffness", [](WalkSpec& s, double v) { s.contact.stiffness = v; }},
    RealKey{"sim.contact_damping", [](WalkSpec& s, double v) { s.contact.damping = v; }},
    RealKey{"sim.friction", [](WalkSpec& s, double v) { s.walk.world.ground_friction = v; }},
    RealKey{"sim.leg_bandwidth",
            [](WalkSpec& s, double v) { s.walk.world.leg_servo.bandwidth = v; }},
    RealKey{"sim.arm_bandwidth",
            [](WalkSpec& s, double v) { s.walk.world.upper_body_servo.bandwidth = v; }},
    RealKey{"sim.fsr_filter",
            [](WalkSpec& s, double v) { s.walk.world.fsr_filter_time_constant = v; }},
    RealKey{"sim.ground_slope", [](WalkSpec& s, double v) { s.walk.world.ground_slope = v; }},
    RealKey{"sim.ground_slope_direction",
            [](WalkSpec& s, double v) { s.walk.world.ground_slope_direction = v; }},
    RealKey{"mujoco.contact_time_constant",
            [](WalkSpec& s, double v) { s.walk.world.mujoco.contact_time_constant = v; }},
    RealKey{"mujoco.contact_damping_ratio",
            [](WalkSpec& s, double v) { s.walk.world.mujoco.contact_damping_ratio = v; }},
    RealKey{"mujoco.impedance_d0",
            [](WalkSpec& s, double v) { s.walk.world.mujoco.contact_impedance[0] = v; }},
    RealKey{"mujoco.impedance_dwidth",
            [](WalkSpec& s, double v) { s.walk.world.mujoco.contact_impedance[1] = v; }},
    RealKey{"mujoco.impedance_width",
            [](WalkSpec& s, double v) { s.walk.world.mujoco.contact_impedance[2] = v; }},
    RealKey{"mujoco.impratio", [](WalkSpec& s, double v) { s.walk.world.mujoco.impratio = v; }},
    RealKey{"mujoco.tolerance", [](WalkSpec& s, double v) { s.walk.world.mujoco.tolerance = v; }},
    RealKey{"mujoco.leg_servo_damping",
            [](WalkSpec& s, double v) { s.walk.world.mujoco.leg_servo_damping = v; }},
    RealKey{"mujoco.arm_servo_damping",
            [](WalkSpec& s, double v) { s.walk.world.mujoco.upper_body_servo_damping = v; }},
    RealKey{"mujoco.armature", [](WalkSpec& s, double v) { s.walk.world.mujoco.armature = v; }},
    RealKey{"walk.duration", [](WalkSpec& s, double v) { s.walk.duration = v; }},
    RealKey{"walk.settle", [](WalkSpec& s, double v) { s.walk.settle = v; }},
    RealKey{"walk.ramp", [](WalkSpec& s, double v) { s.walk.ramp = v; }},
    RealKey{"walk.push_time", [](WalkSpec& s, double v) { s.push.time = v; }},
    RealKey{"walk.push_impulse", [](WalkSpec& s, double v) { s.push.impulse = v; }},
    RealKey{"walk.push_duration", [](WalkSpec& s, double v) { s.push.duration = v; }},
    RealKey{"walk.sample_period", [](WalkSpec& s, double v) { s.walk.sample_period = v; }},
    RealKey{"walk.ds_threshold", [](WalkSpec& s, double v) { s.walk.ds_load_threshold = v; }},
    RealKey{"walk.fall_height", [](WalkSpec& s, double v) { s.walk.fall_height = v; }},
    RealKey{"walk.fall_tilt", [](WalkSpec& s, double v) { s.walk.fall_tilt = v; }},
    RealKey{"f2.kp", [](WalkSpec& s, double v) { s.walk.kp = v; }},
    RealKey{"f2.kr", [](WalkSpec& s, double v) { s.walk.kr = v; }},
    RealKey{"f2.fall_penalty", [](WalkSpec& s, double v) { s.walk.fall_penalty = v; }},
};

}  // namespace

std::vector<config::FieldSpec> walk_spec_keys() {
  using namespace config::declare;
  return {
      // Matsuoka network, eqs 1-3 and Tables I-II.
      real("cpg.tau", 1.0, above(0), {}, "s", "Time constant tau of eq 1; the paper's A_tau."),
      real("cpg.tau_ratio", 0.5, above(0), at_most(1), "", "tau/tau' (paper: 1/2)."),
      real("cpg.beta", 2.5, above(0), {}, "", "Self-inhibition weight beta of eq 1."),
      real("cpg.u0", 1.7886, above(0), {}, "", "Tonic input u0 of eq 1 (sets the amplitude)."),
      real("cpg.w1", 4.718, {}, {}, "", "Free connecting weight w1 of Table I."),
      real("cpg.w2", -3.907, {}, {}, "", "Free connecting weight w2 of Table I."),
      real("cpg.dt", 0.001, at_least(kMinStep), at_most(0.1), "s", "Fixed RK4 step of eqs 1-2."),

      // Gait generator, eqs 4-10 and 13-16. The paper gives A_x, A_y, A_z in cm.
      real("gait.zc", 0.2395, above(0), {}, "m", "Offset Z_c: pelvis-to-ankle height."),
      real("gait.ax", 0.015, at_least(0), {}, "m", "Sagittal amplitude A_x (eqs 6-7, 15-16)."),
      real("gait.ay", 0.03, at_least(0), {}, "m", "Lateral amplitude A_y (eq 8)."),
      real("gait.az", 0.01, at_least(0), {}, "m", "Vertical amplitude A_z (eqs 4-5, 13-14)."),
      real("gait.a_theta", 0.0, at_least(0), {}, "rad",
           "Shoulder pitch amplitude A_theta (eqs 9-10)."),
      real("gait.uz", 0.0, at_least(0), {}, "",
           "Double-support band u_z of eqs 13-14: double support while |y1-y2| < u_z."),
      nullable_real("gait.ux", at_least(0), {}, "",
                    "Band u_x of eqs 15-16; null means equal to gait.uz."),

      // Sensory feedback, eqs 17-22.
      boolean("feedback.enabled", false, "Feed the FSR signals into eq 1 (eqs 17-22)."),
      real("feedback.k1", 0.0, {}, {}, "1/N", "Gain of S_v in feed_1 (eq 17)."),
      real("feedback.k2", 0.0, {}, {}, "1/N", "Gain of S_l in feed_1 (eq 17)."),
      real("feedback.k3", 0.0, {}, {}, "1/N", "Gain of S_s in feed_3 (eq 19)."),
      real("feedback.k4", 0.0, {}, {}, "1/N", "Gain of S_v in feed_5 (eq 21)."),
      real("feedback.k5", 0.0, {}, {}, "1/N", "Gain of S_l in feed_5 (eq 21)."),
      real("feedback.mass", 5.5, above(0), {}, "kg", "Robot mass m in S_v = F_L + F_R - m g."),

      // f1, eq 23.
      real("f1.kp", 5.0, at_least(0), {}, "1/s", "Weight k_p of the phase term (paper: 5)."),
      real("f1.ka", 1.0, at_least(0), {}, "", "Weight k_a of the amplitude terms."),
      real("f1.duration", 60.0, above(0), at_most(kMaxF1Time), "tau",
           "Simulated time of the free-running network, in units of tau."),
      real("f1.transient", 20.0, at_least(0), at_most(kMaxF1Time), "tau",
           "Time discarded before measuring, so the Table II start has reached the limit "
           "cycle."),
      real("f1.dt", 0.002, at_least(kMinStep), at_most(0.1), "tau", "RK4 step of the f1 rollout."),
      boolean("f1.mirrored_half", true,
              "Integrate the four-neuron reduction of the free-running CPG (neuron i + 4 "
              "follows neuron i without feed); false integrates all eight neurons."),
      real("f1.penalty", 100.0, {}, {}, "", "Fitness of a network that does not oscillate."),

      // The robot in headless physics (f2 and its trace): Bullet, or MuJoCo with sim.engine.
      // The keys whose doc says "Bullet:" are Bullet's alone; MuJoCo's own are mujoco.*.
      text("sim.model", "", "URDF of the robot; empty is the built-in HSR-IX (sim/models)."),
      real("sim.dt", 0.001, at_least(kMinStep), at_most(0.01), "s", "Physics step."),
      integer("sim.iterations", 20, at_least(1), at_most(10000),
              "Bullet: constraint-solver iterations per step (see experiments/README.md for the "
              "convergence study behind 20)."),
      boolean(
          "sim.articulated_warmstarting", true,
          "Bullet: start the solver's motor, limit and contact rows of the robot from last step's "
          "impulses (Bullet's SOLVER_USE_ARTICULATED_WARMSTARTING)."),
      boolean("sim.implicit_cone_friction", false,
              "Bullet: solve each contact's two friction directions as one cone row (its default) "
              "instead of two independent rows."),
      boolean(
          "sim.merge_rigid_links", true,
          "Bullet: build links behind frozen and fixed joints into their parent's body (one mass, "
          "one compound collider)."),
      boolean("sim.body_contact", false,
              "Links other than the feet collide with the ground (false: only the FSR feet do)."),
      boolean("sim.soft_contact", true,
              "Bullet: damped-spring contact under the FSR pads (rigid pads when false)."),
      real("sim.contact_stiffness", 3e4, above(0), {}, "N/m", "Bullet: pad contact stiffness."),
      real("sim.contact_damping", 1e3, above(0), {}, "N s/m", "Bullet: pad contact damping."),
      real("sim.friction", 1.0, at_least(0), {}, "", "Coulomb friction with the ground."),
      real("sim.leg_bandwidth", 50.0, above(0), {}, "1/s",
           "Position bandwidth of the leg servos (harmonic drives)."),
      real("sim.arm_bandwidth", 20.0, above(0), {}, "1/s",
           "Position bandwidth of the upper-body servos (RC servos)."),
      real("sim.fsr_filter", 0.01, at_least(0), {}, "s",
           "Time constant of the FSR low-pass (a real sensor's RC filter); 0 disables."),
      real("sim.ground_slope", 0.0, above(-0.5), below(0.5), "rad",
           "Slope of the ground along sim.ground_slope_direction (positive: uphill)."),
      real("sim.ground_slope_direction", 0.0, at_least(-7.0), at_most(7.0), "rad",
           "Direction the ground rises towards, from the walking direction towards the "
           "robot's left (0: uphill ahead, pi: downhill ahead)."),
      boolean("sim.freeze_upper_body", true,
              "Build the upper-body joints the gait never moves (all but the shoulder "
              "pitches) as rigid."),

      // The second engine (sim.engine: mujoco); see experiments/README.md, "Two engines".
      // Added after runs were stored: at their defaults they leave a config's hash as it was.
      added_later(choice("sim.engine", "bullet", {"bullet", "mujoco"},
                         "Physics engine of the walk: Bullet (validated) or MuJoCo.")),
      added_later(choice("mujoco.integrator", "euler", {"euler", "implicit"},
                         "MuJoCo integrator: semi-implicit Euler (joint damping implicit) or "
                         "implicit in velocity.")),
      added_later(
          choice("mujoco.solver", "newton", {"newton", "cg", "pgs"}, "MuJoCo constraint solver.")),
      added_later(
          choice("mujoco.cone", "pyramidal", {"pyramidal", "elliptic"}, "MuJoCo friction cone.")),
      added_later(integer("mujoco.condim", 3, at_least(1), at_most(6),
                          "Contact dimensionality: 1 frictionless, 3 sliding friction, 4 + "
                          "torsional, 6 + rolling.")),
      added_later(integer("mujoco.iterations", 50, at_least(1), at_most(1000),
                          "MuJoCo constraint-solver iterations per step (at most).")),
      added_later(real("mujoco.tolerance", 1e-8, at_least(0), below(1), "",
                       "MuJoCo solver tolerance (relative improvement at which it stops).")),
      added_later(real("mujoco.contact_time_constant", 0.003, above(0), at_most(1), "s",
                       "solref[0] of the pad contacts: time constant of their spring-damper.")),
      added_later(real("mujoco.contact_damping_ratio", 1.0, above(0), {}, "",
                       "solref[1] of the pad contacts: damping ratio (1: critical).")),
      added_later(real("mujoco.impedance_d0", 0.9, above(0), below(1), "",
                       "solimp[0] of the pad contacts: impedance at zero penetration.")),
      added_later(real("mujoco.impedance_dwidth", 0.95, above(0), below(1), "",
                       "solimp[1] of the pad contacts: impedance at impedance_width.")),
      added_later(real("mujoco.impedance_width", 0.001, above(0), {}, "m",
                       "solimp[2] of the pad contacts: penetration over which it changes.")),
      added_later(real("mujoco.impratio", 1.0, above(0), {}, "",
                       "Frictional-to-normal constraint impedance ratio.")),
      added_later(real("mujoco.leg_servo_damping", 50.0, above(0), {}, "N m s/rad",
                       "Gain kv of the leg servos' velocity loop (force = kv (commanded - "
                       "actual velocity), within the URDF effort).")),
      added_later(real("mujoco.arm_servo_damping", 2.0, above(0), {}, "N m s/rad",
                       "Gain kv of the upper-body servos' velocity loop.")),
      added_later(real("mujoco.armature", 0.005, at_least(0), {}, "kg m^2",
                       "Rotor inertia added to every driven joint.")),

      // The walk that f2 scores (eq 24).
      real("walk.duration", 30.0, above(0), at_most(kOneDay), "s",
           "Walking time after the settle."),
      real("walk.settle", 0.5, at_least(0), at_most(kOneDay), "s",
           "Time holding the CPG's t = 0 pose before the CPG starts."),
      real("walk.ramp", 0.0, at_least(0), {}, "s",
           "Time over which the gait's excursions grow from 0 to full size; 0 starts at "
           "full size."),
      real("walk.push_time", 0.0, at_least(0), {}, "s",
           "When a lateral push starts, after the CPG starts (with walk.push_impulse)."),
      real("walk.push_impulse", 0.0, {}, {}, "N s",
           "Impulse of a lateral push on the pelvis, towards the robot's left; 0: none."),
      real("walk.push_duration", 0.1, above(0), {}, "s", "Time the push is spread over."),
      real("walk.sample_period", 0.01, above(0), at_most(kOneDay), "s",
           "Sampling period of the |pitch| and |roll| sums of eq 24."),
      real("walk.ds_threshold", 0.1, above(0), below(1), "",
           "A foot carries load above this share of m g (double support: both do)."),
      real("walk.fall_height", 0.16, above(0), {}, "m",
           "A fall: the pelvis centre below this height (standing: 0.2695 m)."),
      real("walk.fall_tilt", 0.7853981633974483, above(0), {}, "rad",
           "A fall: the pelvis pitch or roll beyond this (45 degrees)."),
      real("f2.kp", 5.0, at_least(0), {}, "1/rad", "Weight k_p of the pitch sum (paper: 5)."),
      real("f2.kr", 1.0, at_least(0), {}, "1/rad", "Weight k_r of the roll sum (paper: 1)."),
      real("f2.fall_penalty", 1000.0, at_least(0), {}, "",
           "P of eq 24 for a fall: fall_penalty * (2 - time walked / duration)."),
  };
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
    settings.world.foot_contact = contact;
  } else {
    settings.world.foot_contact.reset();
  }
  if (push.impulse != 0.0) settings.pushes.push_back(push);
  return settings;
}

WalkSpec compile_walk_spec(const config::Config& config) {
  WalkSpec spec;
  for (const RealKey& key : kRealKeys) {
    if (key.path == "gait.ux") {
      spec.gait.ux = config.optional_real(key.path);  // null: the same band as gait.uz
    } else {
      key.set(spec, config.real(key.path));
    }
  }
  spec.f1.mirrored_half = config.boolean("f1.mirrored_half");
  spec.walk.feedback_enabled = config.boolean("feedback.enabled");
  spec.walk.freeze_upper_body = config.boolean("sim.freeze_upper_body");
  spec.walk.world.solver.iterations = static_cast<int>(config.integer("sim.iterations"));
  spec.walk.world.solver.articulated_warmstarting = config.boolean("sim.articulated_warmstarting");
  spec.walk.world.solver.implicit_cone_friction = config.boolean("sim.implicit_cone_friction");
  spec.walk.world.merge_rigid_links = config.boolean("sim.merge_rigid_links");
  spec.walk.world.body_contact = config.boolean("sim.body_contact");
  spec.soft_contact = config.boolean("sim.soft_contact");
  sim::WorldSettings& world = spec.walk.world;
  world.engine = config.text("sim.engine") == "mujoco" ? sim::Engine::mujoco : sim::Engine::bullet;
  world.mujoco.integrator = config.text("mujoco.integrator") == "implicit"
                                ? sim::MujocoSettings::Integrator::implicit
                                : sim::MujocoSettings::Integrator::euler;
  const std::string& solver = config.text("mujoco.solver");
  world.mujoco.solver = solver == "cg"    ? sim::MujocoSettings::Solver::cg
                        : solver == "pgs" ? sim::MujocoSettings::Solver::pgs
                                          : sim::MujocoSettings::Solver::newton;
  world.mujoco.elliptic_cone = config.text("mujoco.cone") == "elliptic";
  const auto condim = config.integer("mujoco.condim");
  if (condim != 1 && condim != 3 && condim != 4 && condim != 6) {
    throw config::ConfigError(config.where("mujoco.condim"), "mujoco.condim",
                              "must be 1, 3, 4 or 6, not " + std::to_string(condim));
  }
  world.mujoco.condim = static_cast<int>(condim);
  world.mujoco.iterations = static_cast<int>(config.integer("mujoco.iterations"));
  return spec;
}

SpecSetter walk_spec_setter(std::string_view path) {
  for (const RealKey& key : kRealKeys) {
    if (key.path == path) return key.set;
  }
  return nullptr;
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

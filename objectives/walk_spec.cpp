#include "objectives/walk_spec.hpp"

#include <array>
#include <stdexcept>
#include <string>

#include "core/config/config_error.hpp"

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

sim::WalkSettings WalkSpec::settings() const {
  sim::WalkSettings settings = walk;
  if (soft_contact) {
    settings.world.foot_contact = contact;
  } else {
    settings.world.foot_contact.reset();
  }
  if (push.impulse != 0.0) settings.push = push;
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
    const SpecSetter set = walk_spec_setter(parameter.path);
    if (!set) {
      throw config::ConfigError(parameter.where, "parameters." + parameter.path,
                                "objective " + config.text("objective") + " does not read " +
                                    parameter.path + ", so optimising it would change nothing");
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

#include "experiments/config_views.hpp"

namespace evocpg {

cpg::MatsuokaParams matsuoka_params(const config::Config& config) {
  cpg::MatsuokaParams p;
  p.tau = config.real("cpg.tau");
  p.tau_ratio = config.real("cpg.tau_ratio");
  p.beta = config.real("cpg.beta");
  p.u0 = config.real("cpg.u0");
  p.w1 = config.real("cpg.w1");
  p.w2 = config.real("cpg.w2");
  return p;
}

cpg::GaitParams gait_params(const config::Config& config) {
  cpg::GaitParams p;
  p.zc = config.real("gait.zc");
  p.ax = config.real("gait.ax");
  p.ay = config.real("gait.ay");
  p.az = config.real("gait.az");
  p.a_theta = config.real("gait.a_theta");
  p.uz = config.real("gait.uz");
  p.ux = config.optional_real("gait.ux");
  return p;
}

cpg::F1Params f1_params(const config::Config& config) {
  cpg::F1Params p;
  p.kp = config.real("f1.kp");
  p.ka = config.real("f1.ka");
  p.duration = config.real("f1.duration");
  p.transient = config.real("f1.transient");
  p.dt = config.real("f1.dt");
  p.mirrored_half = config.boolean("f1.mirrored_half");
  p.penalty = config.real("f1.penalty");
  return p;
}

cpg::FeedbackGains feedback_gains(const config::Config& config) {
  cpg::FeedbackGains g;
  g.k1 = config.real("feedback.k1");
  g.k2 = config.real("feedback.k2");
  g.k3 = config.real("feedback.k3");
  g.k4 = config.real("feedback.k4");
  g.k5 = config.real("feedback.k5");
  return g;
}

sim::WalkSettings walk_settings(const config::Config& config) {
  sim::WalkSettings s;
  s.world.solver.time_step = config.real("sim.dt");
  s.world.solver.iterations = static_cast<int>(config.integer("sim.iterations"));
  s.world.solver.articulated_warmstarting = config.boolean("sim.articulated_warmstarting");
  s.world.solver.implicit_cone_friction = config.boolean("sim.implicit_cone_friction");
  s.world.merge_rigid_links = config.boolean("sim.merge_rigid_links");
  s.world.body_contact = config.boolean("sim.body_contact");
  if (config.boolean("sim.soft_contact")) {
    s.world.foot_contact =
        sim::SoftContact{config.real("sim.contact_stiffness"), config.real("sim.contact_damping")};
  } else {
    s.world.foot_contact.reset();
  }
  s.world.ground_friction = config.real("sim.friction");
  s.world.leg_servo.bandwidth = config.real("sim.leg_bandwidth");
  s.world.upper_body_servo.bandwidth = config.real("sim.arm_bandwidth");
  s.world.fsr_filter_time_constant = config.real("sim.fsr_filter");
  s.world.ground_slope = config.real("sim.ground_slope");
  s.world.ground_slope_direction = config.real("sim.ground_slope_direction");
  s.freeze_upper_body = config.boolean("sim.freeze_upper_body");
  s.duration = config.real("walk.duration");
  s.settle = config.real("walk.settle");
  s.ramp = config.real("walk.ramp");
  if (config.real("walk.push_impulse") != 0.0) {
    s.push = sim::Push{config.real("walk.push_time"), config.real("walk.push_impulse"),
                       config.real("walk.push_duration")};
  }
  s.control_period = config.real("cpg.dt");
  s.feedback_enabled = config.boolean("feedback.enabled");
  s.gains = feedback_gains(config);
  s.mass = config.real("feedback.mass");
  s.sample_period = config.real("walk.sample_period");
  s.ds_load_threshold = config.real("walk.ds_threshold");
  s.fall_height = config.real("walk.fall_height");
  s.fall_tilt = config.real("walk.fall_tilt");
  s.kp = config.real("f2.kp");
  s.kr = config.real("f2.kr");
  s.fall_penalty = config.real("f2.fall_penalty");
  return s;
}

}  // namespace evocpg

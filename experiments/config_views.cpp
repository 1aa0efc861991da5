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

}  // namespace evocpg

#include "cpg/gait.hpp"

#include <fmt/format.h>

#include <cmath>

namespace evocpg::cpg {

namespace {

double pair_difference_12(const CpgVector& y) {
  return y[0] - y[1];
}
double pair_difference_34(const CpgVector& y) {
  return y[2] - y[3];
}

// Where the segment from (d0, e0) to (d1, e1) crosses d = level, the interpolated e.
double e_at_crossing(double d0, double e0, double d1, double e1, double level) {
  const double fraction = (d0 - level) / (d0 - d1);
  return e0 + fraction * (e1 - e0);
}

// A'_x of eqs 15-16. Guarded only against a zero latch, which a quarter-period lag never
// produces; then the previous factor stays.
double updated_scaled_ax(double ax, double e_at_zero, double band_entry_e, double previous) {
  if (std::abs(band_entry_e) < 1e-12) return previous;
  return ax * std::abs(e_at_zero) / std::abs(band_entry_e);
}

}  // namespace

GaitModelResult make_gait_model(const GaitParams& params, double amplitude_12) {
  GaitModelResult result;
  const double ux = params.effective_ux();
  if (!(amplitude_12 > 0.0)) {
    result.invalid_reason = fmt::format("amplitude of y1 - y2 is {}, not positive", amplitude_12);
  } else if (!(params.uz >= 0.0 && params.uz < amplitude_12)) {
    result.invalid_reason =
        fmt::format("u_z = {} must lie in [0, A_12 = {:.4f}) for a single-support phase to exist",
                    params.uz, amplitude_12);
  } else if (!(ux >= 0.0 && ux < amplitude_12)) {
    result.invalid_reason =
        fmt::format("u_x = {} must lie in [0, A_12 = {:.4f})", ux, amplitude_12);
  }
  if (!result.invalid_reason.empty()) return result;
  GaitModel model;
  model.params = params;
  model.amplitude_12 = amplitude_12;
  model.ux = ux;
  model.scaled_az = params.az * amplitude_12 / (amplitude_12 - params.uz);
  const double sin_phase_x = ux / amplitude_12;
  model.band_edge_ratio = std::sqrt(1.0 - sin_phase_x * sin_phase_x);
  result.model = model;
  return result;
}

GaitLatches initial_latches(const GaitModel& model, const CpgVector& y0) {
  const double d0 = pair_difference_12(y0);
  const double e0 = pair_difference_34(y0);
  GaitLatches latches;
  // On the limit cycle (d, e) = A (sin phi, -cos phi), so |(d0, e0)| estimates the current
  // amplitude, and e at the edge of the band this start belongs to has the sign of e0.
  latches.band_entry_e = std::copysign(std::hypot(d0, e0) * model.band_edge_ratio, e0);
  latches.scaled_ax = model.params.ax / model.band_edge_ratio;
  // On the limit cycle y3 - y4 < 0 where y1 - y2 passes 0 upwards.
  latches.side = d0 != 0.0 ? std::copysign(1.0, d0) : (e0 < 0.0 ? 1.0 : -1.0);
  latches.previous_d = d0;
  latches.previous_e = e0;
  return latches;
}

GaitLatches update_latches(const GaitModel& model, const GaitLatches& latches, const CpgVector& y) {
  const double d = pair_difference_12(y);
  const double e = pair_difference_34(y);
  const double dp = latches.previous_d;
  const double ep = latches.previous_e;
  GaitLatches next = latches;
  // P'_x: the entry into the band |d| <= u_x, also when a step passes over the whole band
  // (always so for u_x = 0, which then latches e at d = 0 and gives A'_x = A_x, eqs 6-7).
  const bool was_outside = std::abs(dp) > model.ux;
  const double side =
      d > 0.0 ? 1.0 : (d < 0.0 ? -1.0 : (dp != 0.0 ? -std::copysign(1.0, dp) : latches.side));
  const bool crossed_zero = side != latches.side;
  next.side = side;
  if (was_outside && (std::abs(d) <= model.ux || crossed_zero)) {
    const double edge = dp > 0.0 ? model.ux : -model.ux;
    next.band_entry_e = e_at_crossing(dp, ep, d, e, edge);
  }
  // A'_x "periodically updated when y1 - y2 = 0".
  if (crossed_zero) {
    next.scaled_ax = updated_scaled_ax(model.params.ax, e_at_crossing(dp, ep, d, e, 0.0),
                                       next.band_entry_e, latches.scaled_ax);
  }
  next.previous_d = d;
  next.previous_e = e;
  return next;
}

GaitPose gait_pose(const GaitModel& model, const GaitLatches& latches, const CpgVector& y) {
  const GaitParams& p = model.params;
  const double d = pair_difference_12(y);
  const double e = pair_difference_34(y);
  const double uz = p.uz;
  const double ux = model.ux;
  const double az = model.scaled_az;
  const double ax = p.ax;
  const double scaled_ax = latches.scaled_ax;
  const double latched = latches.band_entry_e;
  GaitPose pose;
  // eq 13 (left lifted for d > u_z; both feet at Z_c - A'_z (u_z - |d|) inside the band)
  if (d > uz) {
    pose.pzl = p.zc - az * (d - uz);
  } else if (d >= 0.0) {
    pose.pzl = p.zc + az * (d - uz);
  } else {
    pose.pzl = p.zc - az * (d + uz);
  }
  // eq 14
  if (d < -uz) {
    pose.pzr = p.zc + az * (d + uz);
  } else if (d <= 0.0) {
    pose.pzr = p.zc - az * (d + uz);
  } else {
    pose.pzr = p.zc + az * (d - uz);
  }
  // Eqs 15-16 with "0 <= d" and "d <= 0" resolved by the side latch when d is exactly 0. For
  // u_x = 0 the band is empty and eqs 6-7 hold exactly, also while d rests at 0.
  const bool on_positive_side = d > 0.0 || (d == 0.0 && latches.side > 0.0);
  const bool has_band = ux > 0.0;
  // eq 15, in the paper's (backward-pointing) x
  double paper_pxl = 0.0;
  if (on_positive_side && has_band && d <= ux) {
    paper_pxl = ax * e - 2.0 * scaled_ax * latched;
  } else if (on_positive_side) {
    paper_pxl = (ax - 2.0 * scaled_ax) * e;
  } else {
    paper_pxl = -ax * e;
  }
  // eq 16
  double paper_pxr = 0.0;
  if (!on_positive_side && has_band && d >= -ux) {
    paper_pxr = -ax * e + 2.0 * scaled_ax * latched;
  } else if (!on_positive_side) {
    paper_pxr = (-ax + 2.0 * scaled_ax) * e;
  } else {
    paper_pxr = ax * e;
  }
  pose.pxl = -paper_pxl;
  pose.pxr = -paper_pxr;
  pose.py = p.ay * (y[4] - y[5]);            // eq 8
  pose.theta_l = p.a_theta * (y[6] - y[7]);  // eq 9
  pose.theta_r = -pose.theta_l;              // eq 10
  pose.double_support = std::abs(d) < uz;
  return pose;
}

GaitGenerator::GaitGenerator(const GaitModel& model, const CpgVector& initial_outputs)
    : model_(model),
      latches_(initial_latches(model, initial_outputs)),
      pose_(gait_pose(model_, latches_, initial_outputs)) {}

GaitPose GaitGenerator::step(const CpgVector& y) {
  latches_ = update_latches(model_, latches_, y);
  pose_ = gait_pose(model_, latches_, y);
  return pose_;
}

}  // namespace evocpg::cpg

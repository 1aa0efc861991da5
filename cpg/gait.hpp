#pragma once

#include <optional>
#include <string>

#include "cpg/matsuoka.hpp"

namespace evocpg::cpg {

// Cartesian gait from the CPG outputs: eqs 8-10 and the double-support forms 13-16 of
// eqs 4-7 (u_z = u_x = 0 gives eqs 4-7 back).
//
// Frame of GaitPose: x points in the walking direction. Eqs 6-7 and 15-16 as printed move
// the stance foot forwards relative to the pelvis, i.e. the paper's x axis points opposite
// to the walking direction; pxl and pxr are therefore the printed values negated. z is the
// vertical distance from the pelvis centre (COP) down to each ankle, positive downwards, as
// in eqs 4-5 and 13-14: a smaller value is a lifted foot.

struct GaitParams {
  double zc = 0.2395;  // m, Z_c of eqs 13-14 (23.95 cm in the paper)
  // Amplitude factors of Fig. 7 (A_x = 1.5 cm, A_y = 3 cm, A_z = 1 cm).
  double ax = 0.015;  // m
  double ay = 0.03;   // m
  double az = 0.01;   // m
  // The paper gives no value for A_theta; arms stay still unless it is set.
  double a_theta = 0.0;      // rad
  double uz = 0.4;           // double-support band of eqs 13-14, in units of y1 - y2
  std::optional<double> ux;  // band of eqs 15-16; the same as uz when not set

  double effective_ux() const { return ux.value_or(uz); }

  friend bool operator==(const GaitParams&, const GaitParams&) = default;
};

// The immutable part of the gait: the parameters plus everything derived from the
// free-running limit cycle.
struct GaitModel {
  GaitParams params;
  double amplitude_12 = 1.0;  // A_{1,2}, amplitude of y1 - y2 on the limit cycle
  double ux = 0.0;            // resolved u_x
  // A'_z = A_z A_{1,2} / (A_{1,2} - u_z): keeps the step height 2 A_z A_{1,2} (swing minus
  // stance ankle height at the peak of y1 - y2) independent of u_z.
  double scaled_az = 0.0;
  // cos(phi_x) with sin(phi_x) = u_x / A_{1,2}: on the limit cycle |y3 - y4| at the edge of a
  // double-support band is cos(phi_x) times its value at y1 - y2 = 0 (y3 - y4 lags a quarter
  // period), which is what the latch of eqs 15-16 holds.
  double band_edge_ratio = 1.0;
};

struct GaitModelResult {
  std::optional<GaitModel> model;
  std::string invalid_reason;  // set when model is empty: an EvalStatus::invalid configuration
};

GaitModelResult make_gait_model(const GaitParams& params, double amplitude_12);

// The values eqs 15-16 keep between steps.
struct GaitLatches {
  double band_entry_e = 0.0;  // P'_x: signed y3 - y4 at the entry into the current |y1 - y2| <= u_x
  double scaled_ax = 0.0;     // A'_x = A_x |y3 - y4| / |P'_x|, updated where y1 - y2 = 0
  // Which side of y1 - y2 = 0 the gait is on: +1 after an upward crossing, -1 after a
  // downward one. Needed because both neurons of a pair can be silent together, holding
  // y1 - y2 at exactly 0 for a stretch; reaching 0 counts as the crossing, so during such a
  // stretch each foot keeps the branch of the side being entered (the printed inequalities
  // of eqs 15-16 overlap at 0 and would otherwise move both feet in opposite directions).
  double side = 1.0;
  double previous_d = 0.0;  // y1 - y2 at the previous step
  double previous_e = 0.0;  // y3 - y4 at the previous step
};

struct GaitPose {
  double pzl = 0.0;      // m, pelvis centre to left ankle, vertical (down positive), eq 13
  double pzr = 0.0;      // m, eq 14
  double pxl = 0.0;      // m, pelvis centre to left ankle, along the walking direction, eq 15
  double pxr = 0.0;      // m, eq 16
  double py = 0.0;       // m, eq 8: COP minus the centre of both ankles, lateral; it has the sign
                         // of y1 - y2, positive while the left foot is lifted, and must move the
                         // pelvis towards the right (stance) foot then
  double theta_l = 0.0;  // rad, left shoulder pitch, eq 9
  double theta_r = 0.0;  // rad, eq 10
  bool double_support = false;  // |y1 - y2| < u_z
};

// Latches for a start at outputs y0, set as if the network had been on its limit cycle:
// P'_x = sign(e0) |(d0, e0)| cos(phi_x) and A'_x = A_x / cos(phi_x). At the Table II start
// (d0 = 0, e0 < 0: y1 - y2 about to rise) the side is +1 and eqs 15-16 start continuous with
// eqs 6-7.
GaitLatches initial_latches(const GaitModel& model, const CpgVector& y0);

// Advances the latches to outputs y (the previous step's are in latches).
GaitLatches update_latches(const GaitModel& model, const GaitLatches& latches, const CpgVector& y);

// Eqs 8-10 and 13-16 for outputs y with the given (already updated) latches.
GaitPose gait_pose(const GaitModel& model, const GaitLatches& latches, const CpgVector& y);

class GaitGenerator {
 public:
  GaitGenerator(const GaitModel& model, const CpgVector& initial_outputs);

  // Takes the outputs of the next network step; returns the pose for them.
  GaitPose step(const CpgVector& y);
  // The pose for the outputs of the last step (or the initial ones).
  const GaitPose& pose() const { return pose_; }
  const GaitLatches& latches() const { return latches_; }
  const GaitModel& model() const { return model_; }

 private:
  GaitModel model_;
  GaitLatches latches_;
  GaitPose pose_;
};

}  // namespace evocpg::cpg

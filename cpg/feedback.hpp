#pragma once

#include <array>

#include "cpg/matsuoka.hpp"

namespace evocpg::cpg {

// Sensory feedback of eqs 17-22 from the sole force sensors.

inline constexpr double kGravity = 9.81;  // m/s^2

// Vertical force (N) on each of the four corner pads of one sole. "left"/"right" are the
// robot's own sides, "front" is towards the toes.
struct FootPads {
  double front_left = 0.0;
  double front_right = 0.0;
  double back_left = 0.0;
  double back_right = 0.0;

  double total() const { return front_left + front_right + back_left + back_right; }
  double front() const { return front_left + front_right; }
  double back() const { return back_left + back_right; }
  double left() const { return front_left + back_left; }
  double right() const { return front_right + back_right; }
};

struct FsrReading {
  FootPads left_foot;
  FootPads right_foot;
};

struct FeedbackGains {
  double k1 = 0.0;  // S_v into the vertical pair (eq 17)
  double k2 = 0.0;  // S_l into the vertical pair (eq 17)
  double k3 = 0.0;  // S_s into the sagittal pair (eq 19)
  double k4 = 0.0;  // S_v into the lateral pair (eq 21)
  double k5 = 0.0;  // S_l into the lateral pair (eq 21)
};

// Body-posture signals below eq 22, in newtons.
struct PostureSignals {
  double vertical = 0.0;  // S_v = F_L + F_R - m g
  double lateral = 0.0;   // S_l = F_Ll - F_Lr + F_Rl - F_Rr
  double sagittal = 0.0;  // S_s = (F_Lf - F_Lb) - (F_Rf - F_Rb)
};

PostureSignals posture_signals(const FsrReading& fsr, double robot_mass);

// feed_1..feed_8 of eq 1; index 0 is feed_1.
using CpgFeeds = std::array<double, kCpgNeurons>;

// Eqs 17-22. y12 = y1 - y2 chooses the branch of eqs 17
// and 21; at exactly y1 - y2 = 0 neither branch applies and the S_v term is left out.
CpgFeeds feedback_feeds(const PostureSignals& signals, const FeedbackGains& gains, double y12);

}  // namespace evocpg::cpg

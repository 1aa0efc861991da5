#pragma once

#include <array>
#include <ostream>
#include <vector>

#include "cpg/cpg_controller.hpp"

namespace evocpg::cpg {

// Open-loop rollout (feeds = 0, no physics) of network and gait, for inspection and plots.

struct TraceRow {
  double t = 0.0;  // s
  std::array<double, kCpgNeurons> y{};
  GaitPose pose;
};

// Rows at t = 0, dt, ..., duration (the first is the Table II start).
std::vector<TraceRow> open_loop_trace(const CpgModel& model, double duration, double dt);

// Header "t,y1..y8,pzl,pzr,pxl,pxr,py,theta_l,theta_r,ds" and one line per row; numbers in
// shortest round-trip form, ds as 0/1.
void write_trace_csv(std::ostream& out, const std::vector<TraceRow>& rows);

}  // namespace evocpg::cpg

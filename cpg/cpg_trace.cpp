#include "cpg/cpg_trace.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstddef>
#include <iterator>
#include <string>

namespace evocpg::cpg {

namespace {

TraceRow make_row(const CpgController& controller) {
  TraceRow row;
  row.t = controller.time();
  const CpgVector y = controller.outputs();
  for (int i = 0; i < kCpgNeurons; ++i) row.y[static_cast<std::size_t>(i)] = y[i];
  row.pose = controller.pose();
  return row;
}

}  // namespace

std::vector<TraceRow> open_loop_trace(const CpgModel& model, double duration, double dt) {
  const auto steps = static_cast<std::size_t>(std::llround(duration / dt));
  std::vector<TraceRow> rows;
  rows.reserve(steps + 1);
  CpgController controller(model);
  rows.push_back(make_row(controller));
  const CpgFeeds no_feed{};
  for (std::size_t k = 0; k < steps; ++k) {
    controller.step(no_feed, dt);
    rows.push_back(make_row(controller));
  }
  return rows;
}

void write_trace_csv(std::ostream& out, const std::vector<TraceRow>& rows) {
  out << "t,y1,y2,y3,y4,y5,y6,y7,y8,pzl,pzr,pxl,pxr,py,theta_l,theta_r,ds\n";
  std::string line;
  for (const TraceRow& row : rows) {
    line.clear();
    auto it = std::back_inserter(line);
    fmt::format_to(it, "{}", row.t);
    for (const double y : row.y) fmt::format_to(it, ",{}", y);
    const GaitPose& p = row.pose;
    fmt::format_to(it, ",{},{},{},{},{},{},{},{}\n", p.pzl, p.pzr, p.pxl, p.pxr, p.py, p.theta_l,
                   p.theta_r, p.double_support ? 1 : 0);
    out << line;
  }
}

}  // namespace evocpg::cpg

#include <fmt/format.h>

#include <fstream>

#include "core/config/config.hpp"
#include "core/cpg/cpg_trace.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/config_views.hpp"
#include "experiments/f2_objective.hpp"

namespace evocpg::cli {

namespace {

std::vector<cpg::TraceRow> open_loop_rows(const config::Config& config) {
  const cpg::CpgModelResult built =
      cpg::make_cpg_model(matsuoka_params(config), gait_params(config));
  if (!built.model) {
    throw UsageError(
        fmt::format("cannot trace this CPG ({}): {}", to_string(built.status), built.reason));
  }
  return cpg::open_loop_trace(*built.model, config.real("trace.duration"), config.real("cpg.dt"));
}

// The walk's columns after the CPG's: pelvis attitude and position, the eight FSR pads as
// the controller reads them (filtered), and whether each foot carries load.
void write_walk_csv(std::ostream& out, const std::vector<sim::WalkSample>& samples,
                    std::size_t every) {
  out << "t,y1,y2,y3,y4,y5,y6,y7,y8,pzl,pzr,pxl,pxr,py,theta_l,theta_r,ds,pitch,roll,"
         "pelvis_x,pelvis_y,pelvis_z,fsr_l_fl,fsr_l_fr,fsr_l_bl,fsr_l_br,fsr_r_fl,fsr_r_fr,"
         "fsr_r_bl,fsr_r_br,contact_l,contact_r\n";
  for (std::size_t i = 0; i < samples.size(); i += every) {
    const sim::WalkSample& s = samples[i];
    out << fmt::format("{}", s.t);
    for (double y : s.y) out << fmt::format(",{}", y);
    const cpg::GaitPose& p = s.pose;
    out << fmt::format(",{},{},{},{},{},{},{},{}", p.pzl, p.pzr, p.pxl, p.pxr, p.py, p.theta_l,
                       p.theta_r, p.double_support ? 1 : 0);
    out << fmt::format(",{},{},{},{},{}", s.pitch, s.roll, s.pelvis.x(), s.pelvis.y(),
                       s.pelvis.z());
    for (const auto& foot : s.pads) {
      for (double f : foot) out << fmt::format(",{}", f);
    }
    out << fmt::format(",{},{}\n", s.loaded[0] ? 1 : 0, s.loaded[1] ? 1 : 0);
  }
}

}  // namespace

void add_trace(CLI::App& app, TraceArgs& args) {
  CLI::App* command = app.add_subcommand(
      "trace",
      "Write the time series of the config's CPG and gait (eqs 1-16), and for f2 configs of "
      "the walk (pelvis attitude and position, FSR pads, contacts), as CSV");
  add_config_arguments(*command, args);
  command->add_option("--csv", args.csv, "Output CSV file")->required();
}

int trace_command(const TraceArgs& args) {
  const config::Config config = config::Config::load(args.config, args.overrides);
  const std::string& objective = config.text("objective");
  if (objective != "f1" && objective != "f2") {
    throw UsageError("objective " + objective + " has no CPG to trace");
  }
  const auto every = static_cast<std::size_t>(config.integer("trace.every"));
  std::ofstream out(args.csv);
  if (!out) throw UsageError("cannot write " + args.csv);
  std::size_t rows = 0;
  if (objective == "f1") {
    const std::vector<cpg::TraceRow> all = open_loop_rows(config);
    std::vector<cpg::TraceRow> kept;
    for (std::size_t i = 0; i < all.size(); i += every) kept.push_back(all[i]);
    cpg::write_trace_csv(out, kept);
    rows = kept.size();
  } else {
    // The walk of the config's own values, as long as the config's walk.
    const F2Objective objective_of_config(config, {});
    const sim::WalkResult walk = objective_of_config.walk(config, true);
    write_walk_csv(out, walk.trace, every);
    rows = (walk.trace.size() + every - 1) / every;
    fmt::print(stderr, "walk: {}{}\n", to_string(walk.evaluation.status),
               walk.evaluation.reason.empty() ? "" : " (" + walk.evaluation.reason + ")");
  }
  out.flush();
  if (!out) throw std::runtime_error("writing " + args.csv + " failed");
  fmt::print(stderr, "wrote {} rows to {}\n", rows, args.csv);
  return 0;
}

}  // namespace evocpg::cli

#include <fmt/format.h>

#include <fstream>

#include "core/config/config.hpp"
#include "cpg/cpg_trace.hpp"
#include "experiments/cli/commands.hpp"
#include "objectives/walk_spec.hpp"
#include "run/key_use.hpp"
#include "run/walk_trace_files.hpp"

namespace evocpg::cli {

namespace {

std::vector<cpg::TraceRow> open_loop_rows(const config::Config& config) {
  const WalkSpec spec = compile_walk_spec(config);
  const cpg::CpgModelResult built = cpg::make_cpg_model(spec.cpg, spec.gait);
  if (!built.model) {
    throw UsageError(
        fmt::format("cannot trace this CPG ({}): {}", to_string(built.status), built.reason));
  }
  return cpg::open_loop_trace(*built.model, config.real("trace.duration"), config.real("cpg.dt"));
}

}  // namespace

void add_trace(CLI::App& app, TraceArgs& args) {
  CLI::App* command = app.add_subcommand(
      "trace",
      "Write the time series of the config's CPG and gait (eqs 1-16), and for f2 configs of "
      "the walk (pelvis attitude and position, FSR pads, contacts), as CSV");
  add_config_or_run_arguments(*command, args, args);
  command->add_option("--csv", args.csv, "Output CSV file")->required();
  command->add_option("--skeleton", args.skeleton,
                      "Also write the robot's link positions over time as JSON, for "
                      "scripts/animate_walk.py (f2 configs)");
}

int trace_command(const TraceArgs& args) {
  const NamedConfig loaded = load_named_config(args, args);
  const config::Config& config = loaded.config;
  if (!loaded.candidate) check_keys_in_use(config);
  const std::string& objective = config.text("objective");
  if (objective != "f2" && !args.skeleton.empty()) {
    throw UsageError("--skeleton needs a walk: objective f2");
  }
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
    std::ofstream skeleton;
    if (!args.skeleton.empty()) skeleton.open(args.skeleton);
    const TracedWalk walk = trace_walk(config, out, args.skeleton.empty() ? nullptr : &skeleton);
    if (!args.skeleton.empty() && !skeleton) throw UsageError("cannot write " + args.skeleton);
    rows = walk.rows;
    fmt::print(stderr, "walk: {}{}\n", to_string(walk.evaluation.status),
               walk.evaluation.reason.empty() ? "" : " (" + walk.evaluation.reason + ")");
  }
  out.flush();
  if (!out) throw std::runtime_error("writing " + args.csv + " failed");
  fmt::print(stderr, "wrote {} rows to {}\n", rows, args.csv);
  return 0;
}

}  // namespace evocpg::cli

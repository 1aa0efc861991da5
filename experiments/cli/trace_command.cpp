#include <fmt/format.h>

#include <fstream>

#include "core/config/config.hpp"
#include "core/cpg/cpg_trace.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/config_views.hpp"

namespace evocpg::cli {

void add_trace(CLI::App& app, TraceArgs& args) {
  CLI::App* command = app.add_subcommand(
      "trace", "Write the time series of the config's CPG and gait (eqs 1-16) as CSV");
  add_config_arguments(*command, args);
  command->add_option("--csv", args.csv, "Output CSV file")->required();
}

int trace_command(const TraceArgs& args) {
  const config::Config config = config::Config::load(args.config, args.overrides);
  const std::string& objective = config.text("objective");
  if (objective != "f1") {
    throw UsageError("objective " + objective + " has no CPG to trace");
  }
  const cpg::CpgModelResult built =
      cpg::make_cpg_model(matsuoka_params(config), gait_params(config));
  if (!built.model) {
    throw UsageError(
        fmt::format("cannot trace this CPG ({}): {}", to_string(built.status), built.reason));
  }
  const double dt = config.real("cpg.dt");
  std::vector<cpg::TraceRow> rows =
      cpg::open_loop_trace(*built.model, config.real("trace.duration"), dt);
  const auto every = static_cast<std::size_t>(config.integer("trace.every"));
  std::vector<cpg::TraceRow> kept;
  for (std::size_t i = 0; i < rows.size(); i += every) kept.push_back(rows[i]);

  std::ofstream out(args.csv);
  if (!out) throw UsageError("cannot write " + args.csv);
  cpg::write_trace_csv(out, kept);
  out.flush();
  if (!out) throw std::runtime_error("writing " + args.csv + " failed");
  fmt::print(stderr, "wrote {} rows ({} s at {} s per row) to {}\n", kept.size(),
             config.real("trace.duration"), dt * static_cast<double>(every), args.csv);
  return 0;
}

}  // namespace evocpg::cli

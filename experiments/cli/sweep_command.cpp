#include "core/config/command_line_sweep.hpp"
#include "core/config/config.hpp"
#include "experiments/cli/aligned_table.hpp"
#include "experiments/cli/commands.hpp"
#include "run/evocpg_schema.hpp"
#include "run/sweep.hpp"

namespace evocpg::cli {

void add_sweep(CLI::App& app, SweepArgs& args) {
  CLI::App* command = app.add_subcommand(
      "sweep",
      "Run every config a sweep: section and the command line's key=a,b,c describe, skipping "
      "finished runs");
  add_config_arguments(*command, args);
  command->add_option("--out", args.out, "Sweep directory: one run per config hash")->required();
  command->add_option("--jobs", args.jobs, "Local evaluator threads (0: every core)")
      ->check(CLI::NonNegativeNumber);
  command
      ->add_option("--concurrent", args.concurrent,
                   "Points run at once on the shared pool (0: enough to keep it busy)")
      ->check(CLI::Range(0, 1024));
}

int sweep_command(const SweepArgs& args) {
  const config::CommandLineSweep swept = config::split_command_line_sweep(args.overrides);
  const config::Config base =
      config::Config::load(args.config, swept.overrides, evocpg::evocpg_schema())
          .with_grid_axes(swept.axes);
  const SweepTable table = run_sweep(base, args.config, args.out, args.jobs, args.concurrent);
  std::vector<std::vector<std::string>> rows{table.header};
  rows.insert(rows.end(), table.rows.begin(), table.rows.end());
  print_aligned(rows);
  return table.all_finished ? 0 : 130;
}

}  // namespace evocpg::cli

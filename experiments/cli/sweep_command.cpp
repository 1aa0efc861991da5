#include <fmt/format.h>

#include <algorithm>

#include "core/config/config.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/evocpg_schema.hpp"
#include "experiments/run/sweep.hpp"

namespace evocpg::cli {

namespace {

void print_table(const SweepTable& table) {
  std::vector<std::vector<std::string>> rows{table.header};
  rows.insert(rows.end(), table.rows.begin(), table.rows.end());
  const std::vector<std::string>& header = table.header;
  std::vector<std::size_t> widths(header.size(), 0);
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) widths[i] = std::max(widths[i], row[i].size());
  }
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t i = 0; i < row.size(); ++i) {
      line += i + 1 < row.size() ? fmt::format("{:<{}}", row[i], widths[i] + 2) : row[i];
    }
    fmt::print("{}\n", line);
  }
}

}  // namespace

void add_sweep(CLI::App& app, SweepArgs& args) {
  CLI::App* command = app.add_subcommand(
      "sweep", "Run every config a sweep: section describes, skipping finished runs");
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
  const config::Config base =
      config::Config::load(args.config, args.overrides, evocpg::evocpg_schema());
  const SweepTable table = run_sweep(base, args.config, args.out, args.jobs, args.concurrent);
  print_table(table);
  return table.all_finished ? 0 : 130;
}

}  // namespace evocpg::cli

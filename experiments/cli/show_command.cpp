#include <fmt/format.h>

#include <iostream>

#include "core/store/run_reader.hpp"
#include "experiments/cli/commands.hpp"

namespace evocpg::cli {

void add_show(CLI::App& app, ShowArgs& args) {
  CLI::App* command = app.add_subcommand("show", "Summarise a run directory");
  command->add_option("directory", args.directory, "Run directory")->required();
  command->add_flag("--json", args.json, "Print the summary as JSON");
}

int show_command(const ShowArgs& args) {
  const store::RunSummary summary = store::RunReader(args.directory).summary();
  if (args.json) {
    std::cout << store::to_json(summary).dump(2) << '\n';
    return 0;
  }
  fmt::print("status       {}\ngenerations  {}\nevaluations  {}\n", summary.status,
             summary.generations, summary.evaluations);
  if (!summary.termination.empty()) fmt::print("termination  {}\n", summary.termination);
  if (summary.has_best) {
    fmt::print("best fitness {:.10g}\n", summary.best_fitness);
    for (const auto& [name, value] : summary.best_parameters) {
      fmt::print("  {:<20} {:.10g}\n", name, value);
    }
  }
  return 0;
}

}  // namespace evocpg::cli

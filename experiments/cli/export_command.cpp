#include <fmt/format.h>

#include <filesystem>

#include "experiments/cli/commands.hpp"
#include "experiments/history_tables.hpp"
#include "run/run_status.hpp"

namespace evocpg::cli {

void add_export(CLI::App& app, ExportArgs& args) {
  CLI::App* command =
      app.add_subcommand("export", "Write a run's history, or a sweep's, as CSV files");
  command->add_option("directory", args.directory, "Run or sweep directory")->required();
  command
      ->add_option("--csv", args.csv,
                   "Directory for the tables (created if missing): of a run generations.csv "
                   "and evaluations.csv, of a sweep points.csv and generations.csv")
      ->required();
}

namespace {

int export_sweep(const ExportArgs& args) {
  const std::vector<ExportedPoint> points = export_sweep_tables(args.directory, args.csv);
  int generations = 0;
  for (const ExportedPoint& point : points) {
    if (point.head) generations += point.head->summary.generations;
  }
  fmt::print("{}: {} points, {} generations -> {}/points.csv, generations.csv\n", args.directory,
             points.size(), generations, args.csv);
  return 0;
}

}  // namespace

int export_command(const ExportArgs& args) {
  if (is_sweep_directory(args.directory)) return export_sweep(args);
  const ExportedRun exported = export_run_tables(args.directory, args.csv);
  fmt::print("{}: {} generations, {} evaluations -> {}/generations.csv, evaluations.csv\n",
             args.directory, exported.head.summary.generations, exported.head.summary.evaluations,
             args.csv);
  return 0;
}

}  // namespace evocpg::cli

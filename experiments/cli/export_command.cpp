#include <fmt/format.h>

#include <filesystem>
#include <set>

#include "core/store/run_reader.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/csv_writer.hpp"

namespace evocpg::cli {

namespace {

// The search space's names when the store knows them (objectives over config keys), else
// x0, x1, ... (the benchmarks' own spaces).
std::vector<std::string> value_names(const store::StoredRun& run, std::size_t count) {
  if (run.parameter_names.size() == count) return run.parameter_names;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < count; ++i) names.push_back("x" + std::to_string(i));
  return names;
}

}  // namespace

void add_export(CLI::App& app, ExportArgs& args) {
  CLI::App* command = app.add_subcommand("export", "Write a run's history as CSV files");
  command->add_option("directory", args.directory, "Run directory")->required();
  command
      ->add_option("--csv", args.csv,
                   "Directory for generations.csv and evaluations.csv (created if missing)")
      ->required();
}

int export_command(const ExportArgs& args) {
  const store::RunReader reader(args.directory);
  const std::vector<store::GenerationRecord> history = reader.history();
  std::size_t dimensions = 0;
  std::set<std::string> metric_names;
  for (const auto& generation : history) {
    dimensions = std::max(dimensions, generation.best_values.size());
    for (const auto& e : generation.evaluations) {
      dimensions = std::max(dimensions, e.values.size());
      for (const auto& [name, value] : e.result.evaluation.metrics) metric_names.insert(name);
    }
  }
  const std::vector<std::string> names = value_names(reader.run(), dimensions);
  std::filesystem::create_directories(args.csv);

  CsvWriter generations(std::filesystem::path(args.csv) / "generations.csv");
  std::vector<std::string> header{"generation", "best_fitness", "mean_fitness", "evaluations",
                                  "wall_time_s"};
  for (const auto& name : names) header.push_back("best." + name);
  generations.row(header);
  for (const auto& g : history) {
    std::vector<std::string> row{std::to_string(g.generation), CsvWriter::number(g.best_fitness),
                                 CsvWriter::number(g.mean_fitness),
                                 std::to_string(g.evaluations.size()),
                                 CsvWriter::number(g.wall_time_s)};
    for (std::size_t i = 0; i < names.size(); ++i) {
      row.push_back(i < g.best_values.size() ? CsvWriter::number(g.best_values[i]) : "");
    }
    generations.row(row);
  }
  generations.close();

  CsvWriter evaluations(std::filesystem::path(args.csv) / "evaluations.csv");
  header = {"generation", "candidate"};
  header.insert(header.end(), names.begin(), names.end());
  header.insert(header.end(), {"bits", "fitness", "status", "reason", "worker", "wall_time_s"});
  header.insert(header.end(), metric_names.begin(), metric_names.end());
  evaluations.row(header);
  for (const auto& g : history) {
    for (const auto& e : g.evaluations) {
      const Evaluation& result = e.result.evaluation;
      std::vector<std::string> row{std::to_string(e.generation), std::to_string(e.index)};
      for (std::size_t i = 0; i < names.size(); ++i) {
        row.push_back(i < e.values.size() ? CsvWriter::number(e.values[i]) : "");
      }
      row.insert(row.end(),
                 {e.bits, CsvWriter::number(result.fitness), std::string(to_string(result.status)),
                  result.reason, e.result.worker, CsvWriter::number(e.result.wall_time_s)});
      for (const auto& metric : metric_names) {
        const auto it = result.metrics.find(metric);
        row.push_back(it == result.metrics.end() ? "" : CsvWriter::number(it->second));
      }
      evaluations.row(row);
    }
  }
  evaluations.close();
  fmt::print("{}: {} generations, {} evaluations -> {}/generations.csv, evaluations.csv\n",
             args.directory, history.size(), reader.summary().evaluations, args.csv);
  return 0;
}

}  // namespace evocpg::cli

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

void create_output_directory(const std::filesystem::path& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) {
    throw UsageError(fmt::format("cannot create the output directory {}: {}", directory.string(),
                                 error.message()));
  }
}

void add_export(CLI::App& app, ExportArgs& args) {
  CLI::App* command = app.add_subcommand("export", "Write a run's history as CSV files");
  command->add_option("directory", args.directory, "Run directory")->required();
  command
      ->add_option("--csv", args.csv,
                   "Directory for generations.csv and evaluations.csv (created if missing)")
      ->required();
}

namespace {

// A run's history as two CSV files, written one generation at a time.
class CsvExport {
 public:
  CsvExport(const std::filesystem::path& directory, const std::vector<std::string>& names,
            const std::set<std::string>& metric_names)
      : names_(names),
        metric_names_(metric_names),
        generations_(directory / "generations.csv"),
        evaluations_(directory / "evaluations.csv") {
    std::vector<std::string> header{"generation", "best_fitness", "mean_fitness", "evaluations",
                                    "wall_time_s"};
    for (const auto& name : names_) header.push_back("best." + name);
    generations_.row(header);
    header = {"generation", "candidate"};
    header.insert(header.end(), names_.begin(), names_.end());
    header.insert(header.end(), {"bits", "fitness", "status", "reason", "worker", "wall_time_s"});
    header.insert(header.end(), metric_names_.begin(), metric_names_.end());
    evaluations_.row(header);
  }

  void add(const store::GenerationRecord& g) {
    std::vector<std::string> row{std::to_string(g.generation), CsvWriter::number(g.best_fitness),
                                 CsvWriter::number(g.mean_fitness),
                                 std::to_string(g.evaluations.size()),
                                 CsvWriter::number(g.wall_time_s)};
    for (std::size_t i = 0; i < names_.size(); ++i) {
      row.push_back(i < g.best_values.size() ? CsvWriter::number(g.best_values[i]) : "");
    }
    generations_.row(row);
    for (const auto& e : g.evaluations) {
      const Evaluation& result = e.result.evaluation;
      row = {std::to_string(e.generation), std::to_string(e.index)};
      for (std::size_t i = 0; i < names_.size(); ++i) {
        row.push_back(i < e.values.size() ? CsvWriter::number(e.values[i]) : "");
      }
      row.insert(row.end(),
                 {e.bits, CsvWriter::number(result.fitness), std::string(to_string(result.status)),
                  result.reason, e.result.worker, CsvWriter::number(e.result.wall_time_s)});
      for (const auto& metric : metric_names_) {
        const auto it = result.metrics.find(metric);
        row.push_back(it == result.metrics.end() ? "" : CsvWriter::number(it->second));
      }
      evaluations_.row(row);
    }
  }

  void close() {
    generations_.close();
    evaluations_.close();
  }

 private:
  const std::vector<std::string>& names_;
  const std::set<std::string>& metric_names_;
  CsvWriter generations_;
  CsvWriter evaluations_;
};

}  // namespace

int export_command(const ExportArgs& args) {
  store::StoreHead head;
  // Twice through one snapshot, a generation at a time: the columns (the values' count, every
  // metric's name) are known only once the whole history, verified, has been read.
  store::read_run_snapshot(args.directory, [&](const store::sqlite::Database& database) {
    std::size_t dimensions = 0;
    std::set<std::string> metric_names;
    head = store::verify_store(database, store::FileCheck::quick,
                               [&](const store::GenerationRecord& generation) {
                                 dimensions = std::max(dimensions, generation.best_values.size());
                                 for (const auto& e : generation.evaluations) {
                                   dimensions = std::max(dimensions, e.values.size());
                                   for (const auto& [name, value] : e.result.evaluation.metrics) {
                                     metric_names.insert(name);
                                   }
                                 }
                               });
    const std::vector<std::string> names = value_names(head.run, dimensions);
    create_output_directory(args.csv);
    CsvExport csv(args.csv, names, metric_names);
    store::verify_store(database, store::FileCheck::none,
                        [&](const store::GenerationRecord& generation) { csv.add(generation); });
    csv.close();
  });
  fmt::print("{}: {} generations, {} evaluations -> {}/generations.csv, evaluations.csv\n",
             args.directory, head.summary.generations, head.summary.evaluations, args.csv);
  return 0;
}

}  // namespace evocpg::cli

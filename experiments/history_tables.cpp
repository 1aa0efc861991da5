#include "experiments/history_tables.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "core/store/run_reader.hpp"
#include "core/store/store_schema.hpp"
#include "run/csv_writer.hpp"
#include "run/usage_error.hpp"

namespace evocpg {

namespace {

void create_output_directory(const std::filesystem::path& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) {
    throw UsageError(fmt::format("cannot create the output directory {}: {}", directory.string(),
                                 error.message()));
  }
}

// The search space's names when the store knows them (objectives over config keys), else
// x0, x1, ... (the benchmarks' own spaces).
std::vector<std::string> value_names(const store::StoredRun& run, std::size_t count) {
  if (run.parameter_names.size() == count) return run.parameter_names;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < count; ++i) names.push_back(fmt::format("x{}", i));
  return names;
}

std::vector<std::string> generations_header(const std::vector<std::string>& leading,
                                            const std::vector<std::string>& best_columns) {
  std::vector<std::string> header = leading;
  header.insert(header.end(),
                {"generation", "best_fitness", "mean_fitness", "evaluations", "wall_time_s"});
  for (const auto& name : best_columns) header.push_back("best." + name);
  return header;
}

// A generation's row after `leading`: its best values under the columns of the run's names
// (`names`), empty under a column the run does not have.
std::vector<std::string> generation_row(const std::vector<std::string>& leading,
                                        const store::GenerationRecord& g,
                                        const std::vector<std::string>& names,
                                        const std::vector<std::string>& best_columns) {
  std::vector<std::string> row = leading;
  row.insert(row.end(), {std::to_string(g.generation), CsvWriter::number(g.best_fitness),
                         CsvWriter::number(g.mean_fitness), std::to_string(g.evaluations.size()),
                         CsvWriter::number(g.wall_time_s)});
  for (const auto& column : best_columns) {
    const auto at = std::find(names.begin(), names.end(), column);
    const auto i = static_cast<std::size_t>(at - names.begin());
    row.push_back(
        at != names.end() && i < g.best_values.size() ? CsvWriter::number(g.best_values[i]) : "");
  }
  return row;
}

// A run's history as two CSV files, written one generation at a time.
class CsvExport {
 public:
  CsvExport(const std::filesystem::path& directory, const std::vector<std::string>& names,
            const std::set<std::string>& metric_names, bool with_evaluations)
      : names_(names), metric_names_(metric_names), generations_(directory / "generations.csv") {
    generations_.row(generations_header({}, names_));
    if (!with_evaluations) return;
    evaluations_.emplace(directory / "evaluations.csv");
    std::vector<std::string> header{"generation", "candidate"};
    header.insert(header.end(), names_.begin(), names_.end());
    header.insert(header.end(), {"bits", "fitness", "status", "reason", "worker", "wall_time_s"});
    header.insert(header.end(), metric_names_.begin(), metric_names_.end());
    evaluations_->row(header);
  }

  void add(const store::GenerationRecord& g) {
    generations_.row(generation_row({}, g, names_, names_));
    if (!evaluations_) return;
    for (const auto& e : g.evaluations) {
      const Evaluation& result = e.result.evaluation;
      std::vector<std::string> row{std::to_string(e.generation), std::to_string(e.index)};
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
      evaluations_->row(row);
    }
  }

  void close() {
    generations_.close();
    if (evaluations_) evaluations_->close();
  }

 private:
  const std::vector<std::string>& names_;
  const std::set<std::string>& metric_names_;
  CsvWriter generations_;
  std::optional<CsvWriter> evaluations_;
};

// The names of a run's values as its last committed generation has them (none before its
// first), read in time that does not grow with the run.
struct RunColumns {
  store::StoredRun run;
  std::vector<std::string> names;
};

RunColumns run_columns(const std::filesystem::path& directory) {
  const store::RecentContents contents =
      store::read_recent_generations(directory, 1, store::StoredValues::checksummed);
  const std::size_t count = contents.recent.empty() ? contents.head.run.parameter_names.size()
                                                    : contents.recent.back().best_values.size();
  return {contents.head.run, value_names(contents.head.run, count)};
}

}  // namespace

ExportedRun export_run_tables(const std::filesystem::path& run, const std::filesystem::path& out,
                              bool with_evaluations) {
  ExportedRun exported;
  // Twice through one snapshot, a generation at a time: the columns (the values' count, every
  // metric's name) are known only once the whole history, verified, has been read.
  store::read_run_snapshot(run, [&](const store::sqlite::Database& database) {
    std::size_t dimensions = 0;
    std::set<std::string> metric_names;
    exported.statuses.clear();
    exported.head = store::verify_store(
        database, store::FileCheck::quick, [&](const store::GenerationRecord& generation) {
          dimensions = std::max(dimensions, generation.best_values.size());
          for (const auto& e : generation.evaluations) {
            dimensions = std::max(dimensions, e.values.size());
            ++exported.statuses[std::string(to_string(e.result.evaluation.status))];
            for (const auto& [name, value] : e.result.evaluation.metrics) {
              metric_names.insert(name);
            }
          }
        });
    const std::vector<std::string> names = value_names(exported.head.run, dimensions);
    create_output_directory(out);
    CsvExport csv(out, names, metric_names, with_evaluations);
    store::verify_store(database, store::FileCheck::none,
                        [&](const store::GenerationRecord& generation) { csv.add(generation); });
    csv.close();
  });
  return exported;
}

std::vector<std::optional<store::StoreHead>> export_generations_of_runs(
    const std::filesystem::path& file, const std::vector<std::string>& leading_header,
    const std::vector<LabelledRun>& runs) {
  // The header needs every run's names before the first row: a bounded read of each run
  // first. A run without a store then is left out, even if it has one by the time the
  // others have been written.
  std::vector<std::optional<RunColumns>> columns;
  std::vector<std::string> best_columns;
  for (const LabelledRun& run : runs) {
    columns.emplace_back();
    if (!store::holds_run(run.directory)) continue;
    columns.back() = run_columns(run.directory);
    for (const std::string& name : columns.back()->names) {
      if (std::find(best_columns.begin(), best_columns.end(), name) == best_columns.end()) {
        best_columns.push_back(name);
      }
    }
  }
  if (file.has_parent_path()) create_output_directory(file.parent_path());
  CsvWriter csv(file);
  csv.row(generations_header(leading_header, best_columns));
  std::vector<std::optional<store::StoreHead>> heads(runs.size());
  for (std::size_t r = 0; r < runs.size(); ++r) {
    if (!columns[r]) continue;
    // A snapshot may be read again from its start (read_run_snapshot): its rows are kept until
    // it has been read whole.
    std::vector<std::vector<std::string>> rows;
    store::read_run_snapshot(runs[r].directory, [&](const store::sqlite::Database& database) {
      rows.clear();
      heads[r] = store::verify_store(
          database, store::FileCheck::quick, [&](const store::GenerationRecord& generation) {
            // Names of a run that had no generation at the bounded read: from this one.
            const std::vector<std::string> names =
                columns[r]->names.size() == generation.best_values.size()
                    ? columns[r]->names
                    : value_names(columns[r]->run, generation.best_values.size());
            rows.push_back(generation_row(runs[r].leading, generation, names, best_columns));
          });
    });
    for (const auto& row : rows) csv.row(row);
  }
  csv.close();
  return heads;
}

std::vector<ExportedPoint> export_sweep_tables(const std::filesystem::path& sweep,
                                               const std::filesystem::path& out) {
  std::vector<ExportedPoint> points;
  std::vector<std::string> swept_keys;
  for (SweepPointRow& row : read_sweep_points(sweep)) {
    if (swept_keys.empty()) {
      for (const auto& [key, value] : row.swept_values) swept_keys.push_back(key);
    }
    points.push_back({std::move(row), std::nullopt});
  }
  std::vector<std::string> leading_header{"run"};
  leading_header.insert(leading_header.end(), swept_keys.begin(), swept_keys.end());
  std::vector<LabelledRun> runs;
  for (const ExportedPoint& point : points) {
    std::vector<std::string> leading{point.row.directory};
    for (const auto& [key, value] : point.row.swept_values) leading.push_back(value);
    runs.push_back({sweep / point.row.directory, leading});
  }
  const std::vector<std::optional<store::StoreHead>> heads =
      export_generations_of_runs(out / "generations.csv", leading_header, runs);

  CsvWriter csv(out / "points.csv");
  std::vector<std::string> header = leading_header;
  header.insert(header.end(), {"status", "generations", "evaluations", "best_fitness"});
  csv.row(header);
  for (std::size_t p = 0; p < points.size(); ++p) {
    points[p].head = heads[p];
    std::vector<std::string> row = runs[p].leading;
    if (const auto& head = heads[p]) {
      const store::RunSummary& summary = head->summary;
      row.insert(row.end(), {summary.status, std::to_string(summary.generations),
                             std::to_string(summary.evaluations),
                             summary.has_best ? CsvWriter::number(summary.best_fitness) : ""});
    } else {
      row.insert(row.end(), {"pending", "0", "0", ""});
    }
    csv.row(row);
  }
  csv.close();
  return points;
}

}  // namespace evocpg

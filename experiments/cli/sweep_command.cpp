#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "core/config/config.hpp"
#include "core/config/sweep_expansion.hpp"
#include "core/store/run_lock.hpp"
#include "core/store/run_reader.hpp"
#include "core/store/sqlite_run_store.hpp"
#include "core/store/store_schema.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/csv_writer.hpp"
#include "experiments/evocpg_schema.hpp"
#include "experiments/run/evaluator_provider.hpp"
#include "experiments/run/run_execution.hpp"
#include "experiments/run/stop_signal.hpp"
#include "objectives/problem.hpp"

namespace evocpg::cli {

namespace {

struct SweepRun {
  config::SweepPoint point;
  std::string name;  // the config hash: the run's directory under --out
  store::RunSummary summary;
};

std::vector<std::string> row_of(const SweepRun& run) {
  std::vector<std::string> row{run.name};
  for (const auto& [path, value] : run.point.assignments) row.push_back(value);
  row.push_back(run.summary.status);
  row.push_back(std::to_string(run.summary.generations));
  row.push_back(std::to_string(run.summary.evaluations));
  row.push_back(run.summary.has_best ? CsvWriter::number(run.summary.best_fitness) : "");
  return row;
}

// summary.csv is replaced, never half-written, so a killed sweep leaves a readable one.
void write_summary(const std::filesystem::path& out, const std::vector<std::string>& header,
                   const std::vector<SweepRun>& runs) {
  const std::filesystem::path temporary = out / "summary.csv.tmp";
  CsvWriter csv(temporary);
  csv.row(header);
  for (const auto& run : runs) csv.row(row_of(run));
  csv.close();
  std::filesystem::rename(temporary, out / "summary.csv");
}

void print_table(const std::vector<std::string>& header, const std::vector<SweepRun>& runs) {
  std::vector<std::vector<std::string>> rows{header};
  for (const auto& run : runs) rows.push_back(row_of(run));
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

// Every point must be an optimisation: a run is the unit a sweep stores, skips and resumes.
void require_search_space(const config::SweepPoint& point, const std::string& file) {
  const Problem problem = make_problem(point.config);
  if (problem.space.parameters.empty()) {
    throw UsageError(file +
                     ": a sweep runs one optimisation per point, and this config has no "
                     "parameters section to optimise (add one; configs/sweeps/uz.yaml does)");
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
}

int sweep_command(const SweepArgs& args) {
  const config::Config base =
      config::Config::load(args.config, args.overrides, evocpg::evocpg_schema());
  if (base.sweep().empty()) {
    throw UsageError(args.config + " has no sweep: section; run it with evocpg run");
  }
  std::vector<SweepRun> runs;
  std::set<std::string> names;
  for (auto& point : config::expand_sweep(base)) {
    require_search_space(point, args.config);
    std::string name = point.config.hash();
    // Points that differ only in keys that change no result are one run.
    if (names.insert(name).second) runs.push_back({std::move(point), std::move(name), {}});
  }
  std::vector<std::string> header{"run"};
  for (const auto& path : config::swept_paths(base.sweep())) header.push_back(path);
  header.insert(header.end(), {"status", "generations", "evaluations", "best_fitness"});

  const std::filesystem::path out(args.out);
  std::filesystem::create_directories(out);
  // One sweep per directory: summary.csv has one writer, and a second sweep would only
  // compete for the same cores or workers. Spreading a sweep means giving it more workers.
  const store::RunLock sweep_lock(out);
  for (auto& run : runs) {
    run.summary.status = "pending";
    if (store::holds_run(out / run.name)) run.summary = store::RunReader(out / run.name).summary();
  }
  write_summary(out, header, runs);

  const EvaluatorProvider evaluators(runs.front().point.config, args.jobs);
  install_stop_handlers();
  for (auto& run : runs) {
    if (stop_requested.cancelled()) break;
    if (run.summary.status == "finished") continue;
    const std::filesystem::path directory = out / run.name;
    const auto store = store::holds_run(directory) ? store::SqliteRunStore::open(directory)
                                                   : store::SqliteRunStore::create(directory);
    run.summary = execute_run(run.point.config, args.config, directory, *store, evaluators);
    write_summary(out, header, runs);
  }
  print_table(header, runs);
  const bool all_finished = std::all_of(runs.begin(), runs.end(), [](const SweepRun& run) {
    return run.summary.status == "finished";
  });
  return all_finished ? 0 : 130;
}

}  // namespace evocpg::cli

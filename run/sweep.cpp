#include "run/sweep.hpp"

#include <algorithm>
#include <mutex>
#include <set>

#include "core/config/sweep_expansion.hpp"
#include "core/store/run_lock.hpp"
#include "core/store/run_reader.hpp"
#include "core/store/sqlite_run_store.hpp"
#include "core/store/store_schema.hpp"
#include "objectives/problem.hpp"
#include "optimizers/optimizer_registry.hpp"
#include "run/concurrent_runs.hpp"
#include "run/csv_writer.hpp"
#include "run/evaluator_provider.hpp"
#include "run/key_use.hpp"
#include "run/run_execution.hpp"
#include "run/stop_signal.hpp"
#include "run/sweep_point_links.hpp"
#include "run/usage_error.hpp"

namespace evocpg {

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

std::string sweep_point_name(const std::vector<std::pair<std::string, std::string>>& values) {
  std::string name;
  for (const auto& [path, value] : values) name += (name.empty() ? "" : " ") + path + "=" + value;
  return name;
}

SweepTable run_sweep(const config::Config& base, const std::string& label,
                     const std::filesystem::path& out, int jobs, int concurrent) {
  if (base.sweep().empty()) {
    throw UsageError(label + " has no sweep: section; run it with evocpg run");
  }
  std::vector<SweepRun> runs;
  std::set<std::string> names;
  std::vector<config::SweepPoint> points = config::expand_sweep(base);
  for (const config::SweepPoint& point : points) refuse_parameters_changing_nothing(point.config);
  check_keys_in_use(points.front().config);
  for (auto& point : points) {
    require_search_space(point, label);
    std::string name = point.config.hash();
    // Points that differ only in keys that change no result are one run.
    if (names.insert(name).second) runs.push_back({std::move(point), std::move(name), {}});
  }
  std::vector<std::string> header{"run"};
  for (const auto& path : config::swept_paths(base.sweep())) header.push_back(path);
  header.insert(header.end(), {"status", "generations", "evaluations", "best_fitness"});

  std::filesystem::create_directories(out);
  // One sweep per directory: summary.csv has one writer, and a second sweep would only
  // compete for the same cores or workers. Spreading a sweep means giving it more workers.
  const store::RunLock sweep_lock(out);
  std::vector<SweepRun*> pending;
  int smallest_batch = 0;
  for (auto& run : runs) {
    run.summary.status = "pending";
    if (store::holds_run(out / run.name)) {
      run.summary = store::RunReader(out / run.name).summary();
      link_sweep_point(out, run.name, run.point.assignments);  // a sweep's of before the links
    }
    if (run.summary.status == "finished") continue;
    pending.push_back(&run);
    const int batch = planned_batch_size(run.point.config);
    smallest_batch = smallest_batch == 0 ? batch : std::min(smallest_batch, batch);
  }
  write_summary(out, header, runs);

  const EvaluatorProvider evaluators(runs.front().point.config, jobs);
  PoolCoverage pool(concurrent, evaluators.capacity(), smallest_batch);
  std::mutex summary_mutex;
  install_stop_handlers();
  run_concurrently(
      pending.size(), [&] { return pool.limit(); },
      [&](std::size_t i, const Cancellation& halt) {
        SweepRun& run = *pending[i];
        const std::filesystem::path directory = out / run.name;
        const bool fresh = !store::holds_run(directory);
        const auto store = fresh ? store::SqliteRunStore::create(directory)
                                 : store::SqliteRunStore::open(directory);
        // A point that had a store was linked above.
        if (fresh) link_sweep_point(out, run.name, run.point.assignments);
        const SharedRun shared{sweep_point_name(run.point.assignments), halt, &pool};
        const store::RunSummary summary =
            execute_run(run.point.config, label, directory, *store, evaluators, &shared);
        const std::lock_guard lock(summary_mutex);
        run.summary = summary;
        write_summary(out, header, runs);
      },
      stop_requested);

  SweepTable table{header, {}, true};
  for (const auto& run : runs) {
    table.rows.push_back(row_of(run));
    table.all_finished &= run.summary.status == "finished";
  }
  return table;
}

}  // namespace evocpg

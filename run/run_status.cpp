#include "run/run_status.hpp"

#include <cmath>
#include <limits>

#include "core/config/config.hpp"
#include "core/store/run_lock.hpp"
#include "core/store/run_reader.hpp"
#include "core/store/store_schema.hpp"
#include "optimizers/optimizer_registry.hpp"
#include "run/csv_reader.hpp"
#include "run/eta.hpp"
#include "run/evocpg_schema.hpp"
#include "run/usage_error.hpp"

namespace evocpg {

namespace {

constexpr double unknown = std::numeric_limits<double>::quiet_NaN();

// From the stored config, as the run planned it; a config this build no longer reads tells
// nothing.
int planned_generations_of(const store::StoredRun& run) {
  try {
    return planned_generations(
        config::Config::parse(run.config_yaml, run.config_source, {}, evocpg_schema()));
  } catch (const std::exception&) {
    return 0;
  }
}

// `locked`: whether a writer held the run's lock before its store was read. Looked at after
// the read, the lock of a writer that ended in between would be gone while the store still
// said "running", and an interrupted run would read as killed.
std::string state_of(bool locked, const std::string& stored) {
  if (locked) return "running";
  return stored == "running" ? "stopped" : stored;
}

// Nothing is left to estimate for what no longer runs: a stopped run continues only when
// resumed, at a pace of that time.
void drop_eta_unless_running(RunStatus& status) {
  if (status.state != "running" && status.state != "finished") status.eta_s = unknown;
}

// As read_run_status, but with the time a point still needs even when it does not run: a
// running sweep continues its interrupted points.
RunStatus read_point_status(const std::filesystem::path& directory);

}  // namespace

bool is_sweep_directory(const std::filesystem::path& directory) {
  std::error_code error;
  return std::filesystem::is_regular_file(directory / "summary.csv", error) &&
         !std::filesystem::exists(store::store_file(directory), error);
}

std::vector<SweepPointRow> read_sweep_points(const std::filesystem::path& directory) {
  std::vector<std::vector<std::string>> rows;
  try {
    rows = read_csv_rows(directory / "summary.csv");
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
  std::vector<SweepPointRow> points;
  if (rows.empty()) return points;
  const std::vector<std::string>& header = rows.front();
  // The `run` column (the directory), then the swept values up to the status column.
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const std::vector<std::string>& row = rows[r];
    if (row.empty() || row.front().empty()) continue;
    SweepPointRow point{row.front(), {}};
    for (std::size_t c = 1; c < header.size() && c < row.size() && header[c] != "status"; ++c) {
      point.swept_values.emplace_back(header[c], row[c]);
    }
    points.push_back(std::move(point));
  }
  return points;
}

RunStatus read_run_status(const std::filesystem::path& directory) {
  RunStatus status = read_point_status(directory);
  drop_eta_unless_running(status);
  return status;
}

namespace {

RunStatus read_point_status(const std::filesystem::path& directory) {
  RunStatus status;
  status.directory = directory;
  const bool locked = store::RunLock::held(directory);
  if (!store::holds_run(directory) && locked) {
    status.state = "running";
    status.evaluations_per_s = unknown;
    status.eta_s = unknown;
    return status;
  }
  // The pace is the last generations' (eta_seconds): nothing before them is read.
  const store::RecentContents contents = store::read_recent_generations(
      directory, static_cast<int>(eta_recent_generations), store::StoredValues::checksummed);
  const store::RunSummary& summary = contents.head.summary;
  status.state = state_of(locked, summary.status);
  status.generations = summary.generations;
  // As the writer counted them, or (before the first commit, in an older store) from the
  // stored config.
  status.planned_generations = summary.planned_generations > 0
                                   ? summary.planned_generations
                                   : planned_generations_of(contents.head.run);
  if (summary.has_best) status.best_fitness = summary.best_fitness;
  status.evaluations = summary.evaluations;
  for (const auto& generation : contents.recent) {
    status.generation_times.push_back(generation.wall_time_s);
  }
  const double elapsed = contents.head.wall_time_s;
  status.evaluations_per_s =
      elapsed > 0 ? static_cast<double>(status.evaluations) / elapsed : unknown;
  if (status.state == "finished") {
    status.eta_s = 0.0;
  } else if (status.planned_generations > 0) {
    status.eta_s =
        eta_seconds(status.generation_times, status.planned_generations - status.generations);
  } else {
    status.eta_s = unknown;
  }
  if (!contents.recent.empty() && contents.recent.back().timing) {
    status.workers_seen = contents.recent.back().timing->batch.workers_seen;
  }
  for (const store::QuarantineRecord& q : contents.quarantines) {
    status.quarantined.push_back(q.worker + " (generation " + std::to_string(q.generation) + ")");
  }
  return status;
}

}  // namespace

SweepStatus read_sweep_status(const std::filesystem::path& directory) {
  SweepStatus sweep;
  sweep.directory = directory;
  bool all_finished = true;
  double started_runs_s = 0.0;  // the started points' whole runs, each at its pace
  int started = 0;
  int pending = 0;
  int running = 0;
  double remaining_s = 0.0;
  for (SweepPointRow& row : read_sweep_points(directory)) {
    const std::string& name = row.directory;
    const std::filesystem::path point = directory / name;
    RunStatus status;
    if (store::holds_run(point) || store::RunLock::held(point)) {
      status = read_point_status(point);
    } else {
      status.state = "pending";
      status.evaluations_per_s = unknown;
      status.eta_s = unknown;
    }
    status.directory = name;
    status.swept_values = std::move(row.swept_values);
    all_finished &= status.state == "finished";
    running += status.state == "running" ? 1 : 0;
    if (status.state == "pending") {
      ++pending;
    } else if (!status.generation_times.empty() && status.planned_generations > 0) {
      started_runs_s += eta_seconds(status.generation_times, status.planned_generations);
      ++started;
      remaining_s += status.eta_s;
    } else if (status.state != "finished") {
      remaining_s = unknown;
    }
    sweep.points.push_back(std::move(status));
  }
  if (store::RunLock::held(directory)) {
    sweep.state = "running";
  } else {
    sweep.state = all_finished ? "finished" : "stopped";
  }
  if (pending > 0) remaining_s += started > 0 ? pending * started_runs_s / started : unknown;
  sweep.eta_s = all_finished ? 0.0 : sweep_eta_seconds(remaining_s, running);
  if (sweep.state != "running") {
    if (!all_finished) sweep.eta_s = unknown;
    for (RunStatus& point : sweep.points) drop_eta_unless_running(point);
  }
  return sweep;
}

}  // namespace evocpg

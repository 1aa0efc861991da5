#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace evocpg {

// What a run directory says of its progress (`evocpg status`), read without changing a byte
// of it, while a run writes to it or after.
struct RunStatus {
  std::filesystem::path directory;
  // running (a process holds its writer lock), finished, interrupted, stopped (recorded as
  // running, yet nobody writes it: killed or crashed; resume continues it), pending (a sweep's
  // point without a store yet).
  std::string state;
  int generations = 0;          // committed
  int planned_generations = 0;  // what the optimiser plans; 0 when the stored config tells none
  std::optional<double> best_fitness;
  std::size_t evaluations = 0;
  double evaluations_per_s = 0.0;  // over the committed generations' wall times; NaN: none yet
  // eta_seconds() of the committed generations; NaN: unknown, or the run no longer runs.
  double eta_s = 0.0;
  std::optional<int> workers_seen;  // in the last generation, when the store recorded it
  // Wall times of the last committed generations (eta_recent_generations), oldest first.
  std::vector<double> generation_times;
  // Workers evaluator.verify quarantined, "worker (generation G)", in order.
  std::vector<std::string> quarantined;
  // A sweep's point: its swept keys and their values, as summary.csv has them.
  std::vector<std::pair<std::string, std::string>> swept_values;
};

// A sweep directory (summary.csv and one run directory per point, run/sweep.hpp).
struct SweepStatus {
  std::filesystem::path directory;
  std::string state;              // running (the sweep holds its lock), finished, stopped
  std::vector<RunStatus> points;  // in summary.csv's order; directory relative to the sweep's
  // The unfinished points' ETAs, a pending point counting as a whole run at the mean pace of
  // the points started, shared among the points running at once (sweep_eta_seconds). NaN
  // while no point has a committed generation, and once the sweep stopped (its points that do
  // not run then have none either).
  double eta_s = 0.0;
};

// A point of a sweep directory as its summary.csv lists it: its run directory (the config hash,
// relative to the sweep's) and its swept keys with their values, in the table's order.
struct SweepPointRow {
  std::string directory;
  std::vector<std::pair<std::string, std::string>> swept_values;
};

bool is_sweep_directory(const std::filesystem::path& directory);
// summary.csv's points, in its order; UsageError naming the file when it cannot be read.
std::vector<SweepPointRow> read_sweep_points(const std::filesystem::path& directory);
// BadStoreError for a directory without an intact store (unless a writer holds its lock and
// has not created the store yet: a run starting, 0 generations).
RunStatus read_run_status(const std::filesystem::path& directory);
SweepStatus read_sweep_status(const std::filesystem::path& directory);

}  // namespace evocpg

#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/store/store_contents.hpp"
#include "run/run_status.hpp"

namespace evocpg {

// What `evocpg export` read of a run while it wrote the run's tables.
struct ExportedRun {
  store::StoreHead head;
  // The evaluations of every committed generation, counted by status (ok, failed, ...).
  std::map<std::string, std::size_t> statuses;
};

// A run's history as `evocpg export RUN --csv OUT` writes it: OUT/generations.csv (one row a
// generation: generation, best_fitness, mean_fitness, evaluations, wall_time_s, best.<name>)
// and, `with_evaluations`, OUT/evaluations.csv (one row an evaluation), from one snapshot of
// the store verified whole, a generation at a time. OUT is created once the store has been
// verified (UsageError when it cannot be). Throws BadStoreError for a directory without an
// intact store.
ExportedRun export_run_tables(const std::filesystem::path& run, const std::filesystem::path& out,
                              bool with_evaluations = true);

// A run exported with others into one table: its directory and the values of the table's
// leading columns (a sweep's point: its directory and swept values).
struct LabelledRun {
  std::filesystem::path directory;
  std::vector<std::string> leading;
};

// Every generation of every run of `runs` as one generations.csv at `file`: the columns
// `leading_header` names, then those of a run's generations.csv, with the best.<name> columns
// of all the runs (in the order they first appear); its directory is created as for a run.
// Each run is read in one snapshot and verified whole. Each run's head as its rows were read, in
// the order of `runs`; none for a run without a store.
std::vector<std::optional<store::StoreHead>> export_generations_of_runs(
    const std::filesystem::path& file, const std::vector<std::string>& leading_header,
    const std::vector<LabelledRun>& runs);

// A sweep's point as its tables were written: summary.csv's row and its run's head (none while
// the point is pending).
struct ExportedPoint {
  SweepPointRow row;
  std::optional<store::StoreHead> head;
};

// `evocpg export SWEEP --csv OUT` of a sweep directory: OUT/points.csv (one row a point: run,
// the swept keys, status, generations, evaluations, best_fitness, each from the point's store,
// `pending` without one) and OUT/generations.csv (every generation of every point, after run
// and the swept keys), OUT created as for a run. The points in summary.csv's order.
std::vector<ExportedPoint> export_sweep_tables(const std::filesystem::path& sweep,
                                               const std::filesystem::path& out);

}  // namespace evocpg

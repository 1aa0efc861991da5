#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/config/config.hpp"

namespace evocpg {

// A sweep's table: one row per run (its directory under the sweep's, the swept values, status,
// generations, evaluations, best fitness), as summary.csv holds it.
struct SweepTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  bool all_finished = false;
};

// A point as its swept values name it wherever it is shown: "cpg.tau=0.8 seed=1". Its
// directory keeps the config hash, which a resume and the points that differ in nothing
// that changes a result share; a link beside it carries the values (run/sweep_point_links).
std::string sweep_point_name(const std::vector<std::pair<std::string, std::string>>& values);

// Runs every point of `base`'s sweep: section as one optimisation into `out`/<config hash>,
// linked to from `out`/<its swept values> once the directory is there (link_sweep_point),
// skipping finished runs and resuming interrupted ones, up to `concurrent` at once on one
// shared pool (local threads, `jobs` as evocpg run --jobs takes it, or DDS workers); with
// `concurrent` 0, enough at once that their batches cover the pool. A point's store is the
// one it would have alone, bit for bit but for wall times and worker names. summary.csv is
// rewritten as each run ends. Once the stop signal arrives no run starts and the running
// ones are abandoned as a run is. `label` names the sweep's config in the runs' header
// lines. Throws UsageError for a config without a sweep or a point without a search space.
SweepTable run_sweep(const config::Config& base, const std::string& label,
                     const std::filesystem::path& out, int jobs, int concurrent);

}  // namespace evocpg

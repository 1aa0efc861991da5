#pragma once

#include <filesystem>
#include <string>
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

// Runs every point of `base`'s sweep: section as one optimisation into `out`/<config hash>,
// skipping finished runs and resuming interrupted ones, one after another on one evaluator
// (`jobs` as evocpg run --jobs takes it). summary.csv is rewritten after each run. Stops
// between runs, or abandons the running one, once the stop signal arrives. `label` names the
// sweep's config in the runs' header lines. Throws UsageError for a config without a sweep
// or a point without a search space.
SweepTable run_sweep(const config::Config& base, const std::string& label,
                     const std::filesystem::path& out, int jobs);

}  // namespace evocpg

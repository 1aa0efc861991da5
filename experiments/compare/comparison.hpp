#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace evocpg::compare {

// What `evocpg experiment compare` asks for: empty name lists mean every problem and every
// optimiser of the default comparison.
struct ComparisonRequest {
  std::filesystem::path out;
  std::filesystem::path source;  // the repository whose configs/ are compared
  std::vector<std::string> problems;
  std::vector<std::string> optimizers;
  int seeds = 10;
  int jobs = 0;  // runs side by side; 0: every core
};

// Runs every (problem, optimiser, seed) of the request that `out/runs/` does not hold yet,
// each written as soon as it ends (so a stopped comparison continues where it stopped), then
// writes each problem's tables and curves, summary.md and problems.json into `out`. Returns
// the summary. Throws UsageError for a problem or optimiser name that does not exist.
std::string run_comparison(const ComparisonRequest& request);

}  // namespace evocpg::compare

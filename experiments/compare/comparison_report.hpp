#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "experiments/compare/compared_run.hpp"
#include "experiments/compare/comparison_plan.hpp"

namespace evocpg::compare {

// Writes DIR/<problem>_curves.csv (optimizer, evaluations, q25, median, q75 of the best so
// far, for scripts/plot_compare.py) and DIR/<problem>_summary.csv, and returns the problem's
// markdown table. Optimisers appear in the plan's order; `traces` may hold any subset.
std::string write_problem_report(const ComparedProblem& problem,
                                 const std::vector<RunTrace>& traces,
                                 const std::filesystem::path& directory);

}  // namespace evocpg::compare

#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace evocpg::compare {

// One contestant: config overrides on top of the problem's own (which fix the budget).
struct ComparedOptimizer {
  std::string name;  // "qea", "qea+LN_BOBYQA", "random", "GN_CRS2_LM", ...
  std::vector<std::string> overrides;
};

struct ComparedProblem {
  std::string name;   // "f1", "f2", "dejong2", "knapsack"
  std::string title;  // for tables and plots
  std::filesystem::path config;
  std::vector<std::string> overrides;  // applied to every optimiser (short walks for f2)
  int budget = 0;                      // evaluations, the same for every optimiser
  bool minimize = true;
  double target = 0.0;  // "reached" means best <= target (minimising) or >= (maximising)
  std::string target_text;
  std::string fitness_label;  // y axis of the plot, with its unit
  std::vector<ComparedOptimizer> optimizers;
};

// The full comparison of experiments/README.md: f1, f2 on short Fig. 8 walks, De Jong F2 and
// the 100-item knapsack, each optimiser at the problem's QEA budget. Config paths are under
// `source_dir` (the repository).
std::vector<ComparedProblem> default_comparison(const std::filesystem::path& source_dir);

}  // namespace evocpg::compare

#pragma once

#include <optional>
#include <string>
#include <vector>

#include "experiments/compare/compared_run.hpp"

namespace evocpg::compare {

struct Quartiles {
  double q25 = 0.0;
  double median = 0.0;
  double q75 = 0.0;
};

// Linear interpolation between order statistics (R's type 7); `values` must not be empty.
Quartiles quartiles(std::vector<double> values);

// A run that stopped before the budget (a converged local algorithm) keeps its last best.
double best_after(const RunTrace& trace, int evaluations);

// The first evaluation count at which the run's best reached the target; nullopt if never.
std::optional<int> evaluations_to_target(const RunTrace& trace, double target, bool minimize);

// Evaluation counts to sample anytime curves at: about `points` of them, spaced evenly on a
// log axis from 1 to `budget`, always ending at `budget`.
std::vector<int> checkpoints(int budget, int points);

// One optimiser over all its seeds.
struct OptimizerSummary {
  std::string optimizer;
  int runs = 0;
  Quartiles final_best;
  int reached = 0;
  std::optional<double> median_evaluations_to_target;  // over all runs, unreached as infinite
  double median_wall_time_s = 0.0;
  double median_evaluations = 0.0;
  int largest_batch = 0;
};

// `traces` of one optimiser on one problem.
OptimizerSummary summarize(const std::vector<RunTrace>& traces, double target, bool minimize,
                           int budget);

}  // namespace evocpg::compare

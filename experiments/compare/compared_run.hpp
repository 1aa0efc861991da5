#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/compare/comparison_plan.hpp"

namespace evocpg::compare {

// What one (problem, optimiser, seed) run leaves for the statistics.
struct RunTrace {
  std::string problem;
  std::string optimizer;
  int seed = 0;
  std::vector<double> best_so_far;  // after each evaluation, in the order evaluated
  double wall_time_s = 0.0;
  int largest_batch = 0;  // the most evaluations one generation could run in parallel
  std::string termination;
};

// Runs one optimiser on one problem through the generation loop of `evocpg run` (so with its
// evaluation seeding), without a store, evaluating on one thread so that wall times compare the
// optimisers' sequential cost (runs of a comparison run side by side instead).
RunTrace run_compared(const ComparedProblem& problem, const ComparedOptimizer& optimizer, int seed);

nlohmann::json to_json(const RunTrace& trace);
RunTrace trace_from_json(const nlohmann::json& json);

}  // namespace evocpg::compare

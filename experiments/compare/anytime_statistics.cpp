#include "experiments/compare/anytime_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace evocpg::compare {

Quartiles quartiles(std::vector<double> values) {
  if (values.empty()) throw std::invalid_argument("quartiles of no values");
  std::sort(values.begin(), values.end());
  const auto at = [&values](double p) {
    const double h = p * static_cast<double>(values.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, values.size() - 1);
    const double fraction = h - static_cast<double>(lo);
    // On an order statistic, or between equal ones, it is that value: an infinite neighbour
    // (a run that never reached the target) must not turn it into 0 * inf.
    if (fraction == 0.0 || values[lo] == values[hi]) return values[lo];
    return values[lo] + fraction * (values[hi] - values[lo]);
  };
  return {at(0.25), at(0.5), at(0.75)};
}

double best_after(const RunTrace& trace, int evaluations) {
  if (trace.best_so_far.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto index =
      std::min<std::size_t>(static_cast<std::size_t>(evaluations), trace.best_so_far.size());
  return trace.best_so_far[index - 1];
}

std::optional<int> evaluations_to_target(const RunTrace& trace, double target, bool minimize) {
  for (std::size_t i = 0; i < trace.best_so_far.size(); ++i) {
    const double best = trace.best_so_far[i];
    if (minimize ? best <= target : best >= target) return static_cast<int>(i + 1);
  }
  return std::nullopt;
}

std::vector<int> checkpoints(int budget, int points) {
  std::vector<int> result;
  for (int i = 0; i < points; ++i) {
    const double fraction = static_cast<double>(i) / static_cast<double>(points - 1);
    const int evaluations =
        static_cast<int>(std::lround(std::pow(static_cast<double>(budget), fraction)));
    if (result.empty() || evaluations > result.back()) result.push_back(evaluations);
  }
  if (result.back() != budget) result.push_back(budget);
  return result;
}

OptimizerSummary summarize(const std::vector<RunTrace>& traces, double target, bool minimize,
                           int budget) {
  OptimizerSummary summary;
  summary.optimizer = traces.front().optimizer;
  summary.runs = static_cast<int>(traces.size());
  std::vector<double> finals;
  std::vector<double> to_target;
  std::vector<double> wall;
  std::vector<double> evaluations;
  for (const RunTrace& trace : traces) {
    finals.push_back(best_after(trace, budget));
    const std::optional<int> reached = evaluations_to_target(trace, target, minimize);
    if (reached) ++summary.reached;
    to_target.push_back(reached ? *reached : HUGE_VAL);
    wall.push_back(trace.wall_time_s);
    evaluations.push_back(static_cast<double>(trace.best_so_far.size()));
    summary.largest_batch = std::max(summary.largest_batch, trace.largest_batch);
  }
  summary.final_best = quartiles(finals);
  const double median_to_target = quartiles(to_target).median;
  if (std::isfinite(median_to_target)) summary.median_evaluations_to_target = median_to_target;
  summary.median_wall_time_s = quartiles(wall).median;
  summary.median_evaluations = quartiles(evaluations).median;
  return summary;
}

}  // namespace evocpg::compare

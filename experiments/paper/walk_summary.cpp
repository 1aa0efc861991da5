#include "experiments/paper/walk_summary.hpp"

#include "run/csv_writer.hpp"

namespace evocpg::paper {

namespace {

const std::vector<std::string> kMetrics = {
    "fell",           "time_walked",      "distance_forward", "distance_commanded",
    "distance_ratio", "distance_lateral", "heading_drift",    "ds_fraction",
    "pitch_abs_mean", "roll_abs_mean"};

}  // namespace

const std::vector<std::string>& walk_columns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> all{"f2", "status"};
    all.insert(all.end(), kMetrics.begin(), kMetrics.end());
    return all;
  }();
  return columns;
}

nlohmann::json walk_numbers(const Evaluation& walk) {
  nlohmann::json numbers = {{"f2", walk.fitness}, {"status", to_string(walk.status)}};
  if (!walk.reason.empty()) numbers["reason"] = walk.reason;
  for (const std::string& metric : kMetrics) {
    const auto found = walk.metrics.find(metric);
    if (found == walk.metrics.end()) continue;
    if (metric == "fell") {
      numbers[metric] = found->second != 0.0;
    } else {
      numbers[metric] = found->second;
    }
  }
  return numbers;
}

std::vector<std::string> walk_cells(const Evaluation& walk) {
  std::vector<std::string> cells{CsvWriter::number(walk.fitness),
                                 std::string(to_string(walk.status))};
  for (const std::string& metric : kMetrics) {
    const auto found = walk.metrics.find(metric);
    cells.push_back(found == walk.metrics.end() ? "" : CsvWriter::number(found->second));
  }
  return cells;
}

}  // namespace evocpg::paper

#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace evocpg::cli {

// What `evocpg report` can show: a run directory, a sweep directory, or the directory of a
// paper experiment (`evocpg experiment ... --out DIR`: DIR/summary.json, figures, run stores).
enum class ReportedDirectory { run, sweep, experiment };

// Which one `directory` is; UsageError naming it when it is none of them or does not exist.
ReportedDirectory reported_directory(const std::filesystem::path& directory);

// One look at a directory for its report: the JSON scripts/report.py renders, and whether
// something still runs there (a run, a sweep's point, an experiment's run).
struct ReportData {
  nlohmann::json json;
  bool running = false;
};

// Gathers a directory's report into a scratch directory of its own, look after look: the
// tables `evocpg export` writes (generations.csv of a run, a sweep's or each experiment's
// runs), and for a walking objective (f2) the trace of its best candidate's walk, as `evocpg
// trace RUN_DIR` writes it. The walk is traced again only when the best has changed.
class ReportGatherer {
 public:
  ReportGatherer(std::filesystem::path directory, ReportedDirectory kind,
                 std::filesystem::path scratch);

  ReportData look();

 private:
  ReportData look_at_run();
  ReportData look_at_sweep();
  ReportData look_at_experiment();
  // The "best_walk" section of a run's report.
  nlohmann::json best_walk(const std::vector<double>& best_values);

  std::filesystem::path directory_;
  ReportedDirectory kind_;
  std::filesystem::path scratch_;
  // The best walk traced last, and for which values.
  std::optional<std::vector<double>> walked_values_;
  nlohmann::json walked_;
};

}  // namespace evocpg::cli

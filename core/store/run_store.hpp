#pragma once

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/config/config.hpp"
#include "core/eval/evaluator.hpp"

namespace evocpg::store {

struct EvaluationRecord {
  int generation = 0;
  std::size_t index = 0;
  std::vector<double> values;
  std::string bits;  // the candidate's bit string, '0'/'1'
  TaskResult result;
};

struct GenerationRecord {
  int generation = 0;
  std::vector<EvaluationRecord> evaluations;
  double best_fitness = 0.0;  // best solution b after this generation
  std::vector<double> best_values;
  double mean_fitness = 0.0;  // of this generation's evaluations
  double wall_time_s = 0.0;
  nlohmann::json optimizer_state;  // everything needed to continue after this generation
};

struct RunSummary {
  std::string status;  // "running", "finished", "interrupted"
  int generations = 0;
  std::size_t evaluations = 0;
  bool has_best = false;
  double best_fitness = 0.0;
  std::vector<std::pair<std::string, double>> best_parameters;
  std::string termination;
};

// Where a run's history goes, one committed generation at a time. The run loop only sees
// this interface, so the storage format can change without touching it.
class RunStore {
 public:
  virtual ~RunStore() = default;
  virtual void begin(const config::Config& config) = 0;
  virtual void commit(const GenerationRecord& generation, const RunSummary& summary) = 0;
  virtual void finish(const RunSummary& summary) = 0;
};

// A run directory of plain files: config.yaml (effective config), generations.jsonl (one
// line per generation with every evaluation), state.json (optimiser state after the last
// generation) and summary.json (what `evocpg show` prints).
class DirectoryRunStore final : public RunStore {
 public:
  explicit DirectoryRunStore(std::filesystem::path directory);

  void begin(const config::Config& config) override;
  void commit(const GenerationRecord& generation, const RunSummary& summary) override;
  void finish(const RunSummary& summary) override;

  const std::filesystem::path& directory() const { return directory_; }

 private:
  std::filesystem::path directory_;
};

nlohmann::json to_json(const RunSummary& summary);
// Reads DIR/summary.json; throws std::runtime_error naming the file when it is missing or bad.
RunSummary read_run_summary(const std::filesystem::path& directory);
nlohmann::json to_json(const Evaluation& evaluation);

}  // namespace evocpg::store

#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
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

// Where a generation's time went: its batch's (BatchStats) and the store's commit of it.
// Records of wall time, like an evaluation's; no two runs need agree on them.
struct GenerationTiming {
  BatchStats batch;
  double commit_s = 0.0;  // measured by the store; what a commit is given here is ignored
};

struct GenerationRecord {
  int generation = 0;
  std::vector<EvaluationRecord> evaluations;
  double best_fitness = 0.0;  // best solution b after this generation
  std::vector<double> best_values;
  double mean_fitness = 0.0;  // of this generation's evaluations
  double wall_time_s = 0.0;
  // Everything needed to continue after this generation. A store keeps only the last
  // committed generation's (of schema 4 on): read back, the others' is null.
  nlohmann::json optimizer_state;
  // None for generations committed before stores recorded it (schema 3), and for a commit
  // that has nothing to record.
  std::optional<GenerationTiming> timing;
};

struct RunSummary {
  std::string status;  // "running", "finished", "interrupted"
  int generations = 0;
  std::size_t evaluations = 0;
  bool has_best = false;
  double best_fitness = 0.0;
  std::vector<std::pair<std::string, double>> best_parameters;
  std::string termination;
  // The generations the optimiser plans, as the run's writer counts them (0: not told), so
  // that a look at the run need not read its config.
  int planned_generations = 0;
};

// Where a previous attempt of a run stopped: everything after its last committed generation.
struct ResumePoint {
  int generations = 0;  // committed generations
  std::size_t evaluations = 0;
  nlohmann::json optimizer_state;     // as saved after the last committed generation
  std::string optimizer_state_place;  // where the store holds it, for a message refusing it
};

// Where a run's history goes, one committed generation at a time. The run loop only sees
// this interface, so the storage format can change without touching it.
class RunStore {
 public:
  virtual ~RunStore() = default;
  // Records (or, continuing a run, checks) the effective config. Returns where the run
  // stopped when it already has committed generations.
  virtual std::optional<ResumePoint> begin(const config::Config& config) = 0;
  // Stores the generation, its evaluations and the optimiser state as one atomic unit.
  virtual void commit(const GenerationRecord& generation, const RunSummary& summary) = 0;
  virtual void finish(const RunSummary& summary) = 0;
};

nlohmann::json to_json(const RunSummary& summary);
nlohmann::json to_json(const Evaluation& evaluation);

}  // namespace evocpg::store

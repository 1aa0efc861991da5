#include "run/optimization_run.hpp"

#include <optional>
#include <vector>

#include "core/store/bad_store_error.hpp"
#include "optimizers/optimizer_registry.hpp"

namespace evocpg {

namespace {

store::RunSummary summary_of(const Optimizer& optimizer, const Problem& problem, int generations,
                             std::size_t evaluations, std::string status) {
  store::RunSummary summary;
  summary.status = std::move(status);
  summary.generations = generations;
  summary.evaluations = evaluations;
  summary.termination = optimizer.termination_reason();
  if (optimizer.has_best()) {
    const Solution best = optimizer.best();
    summary.has_best = true;
    summary.best_fitness = best.fitness;
    for (std::size_t i = 0; i < best.values.size(); ++i) {
      summary.best_parameters.emplace_back(problem.space.parameters[i].name, best.values[i]);
    }
  }
  return summary;
}

// Commits each generation with the optimiser's state after it, so a resume continues there.
class StoreRecorder final : public GenerationObserver {
 public:
  StoreRecorder(store::RunStore& store, const Problem& problem, int planned_generations,
                int generations, std::size_t evaluations)
      : store_(store),
        problem_(problem),
        planned_generations_(planned_generations),
        generations_(generations),
        evaluations_(evaluations) {}

  void generation_done(const GenerationOutcome& outcome) override {
    store::GenerationRecord record;
    record.generation = outcome.generation;
    for (std::size_t i = 0; i < outcome.results.size(); ++i) {
      const Candidate& candidate = outcome.batch[i];
      record.evaluations.push_back({outcome.generation, candidate.index, candidate.values,
                                    to_bit_text(candidate.bits), outcome.results[i]});
    }
    ++generations_;
    evaluations_ += outcome.results.size();
    const Solution best = outcome.optimizer.best();
    record.best_fitness = best.fitness;
    record.best_values = best.values;
    record.mean_fitness = outcome.mean_fitness;
    record.wall_time_s = outcome.wall_time_s;
    record.optimizer_state = outcome.optimizer.save();
    record.timing = store::GenerationTiming{outcome.stats, 0.0};
    store_.commit(record, summary(outcome.optimizer, "running"));
  }

  store::RunSummary summary(const Optimizer& optimizer, std::string status) const {
    store::RunSummary summary =
        summary_of(optimizer, problem_, generations_, evaluations_, std::move(status));
    summary.planned_generations = planned_generations_;
    return summary;
  }

 private:
  store::RunStore& store_;
  const Problem& problem_;
  int planned_generations_;
  int generations_;
  std::size_t evaluations_;
};

}  // namespace

store::RunSummary run_optimization(const config::Config& config, const Problem& problem,
                                   Optimizer& optimizer, Evaluator& evaluator,
                                   store::RunStore& store,
                                   std::span<GenerationObserver* const> observers,
                                   const Cancellation& stop) {
  int generations = 0;
  std::size_t evaluations = 0;
  if (const std::optional<store::ResumePoint> resume = store.begin(config)) {
    // Evaluations are deterministic and the optimiser's state is complete, so continuing
    // from the last committed generation gives the uninterrupted run's history.
    try {
      optimizer.load(resume->optimizer_state);
    } catch (const std::exception& e) {
      // The store verified as intact, yet holds a state this optimiser cannot continue from.
      throw store::BadStoreError("damaged run store: " + resume->optimizer_state_place + ": " +
                                 e.what());
    }
    generations = resume->generations;
    evaluations = resume->evaluations;
  }
  StoreRecorder recorder(store, problem, planned_generations(config), generations, evaluations);
  // The store first: an observer never shows a generation a crash could still lose.
  std::vector<GenerationObserver*> all{&recorder};
  all.insert(all.end(), observers.begin(), observers.end());
  const bool done = run_generations(optimizer, evaluator,
                                    static_cast<std::uint64_t>(config.integer("seed")), all, stop);
  store::RunSummary summary = recorder.summary(optimizer, done ? "finished" : "interrupted");
  store.finish(summary);
  return summary;
}

}  // namespace evocpg

#include "experiments/optimization_run.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <stdexcept>

#include "core/eval/seeding.hpp"
#include "core/store/bad_store_error.hpp"

namespace evocpg {

namespace {

store::RunSummary summary_of(const qea::Optimizer& optimizer, const Problem& problem,
                             int generations, std::size_t evaluations, std::string status) {
  store::RunSummary summary;
  summary.status = std::move(status);
  summary.generations = generations;
  summary.evaluations = evaluations;
  summary.termination = optimizer.termination_reason();
  if (optimizer.has_best()) {
    const qea::Solution best = optimizer.best();
    summary.has_best = true;
    summary.best_fitness = best.fitness;
    for (std::size_t i = 0; i < best.values.size(); ++i) {
      summary.best_parameters.emplace_back(problem.space.parameters[i].name, best.values[i]);
    }
  }
  return summary;
}

}  // namespace

store::RunSummary run_optimization(const config::Config& config, const Problem& problem,
                                   qea::Optimizer& optimizer, Evaluator& evaluator,
                                   store::RunStore& store, ProgressReporter* progress,
                                   const Cancellation& stop) {
  const auto run_seed = static_cast<std::uint64_t>(config.integer("seed"));
  int generations = 0;
  std::size_t evaluations = 0;
  if (const std::optional<store::ResumePoint> resume = store.begin(config)) {
    // Evaluations are deterministic and the optimiser's state is complete, so continuing
    // from the last committed generation gives the uninterrupted run's history.
    try {
      optimizer.load(resume->optimizer_state);
    } catch (const std::exception& e) {
      // The store verified as intact, yet holds a state this optimiser cannot continue from.
      throw store::BadStoreError("damaged run store: table generations, generation " +
                                 std::to_string(resume->generations - 1) +
                                 ": column optimizer_state: " + e.what());
    }
    generations = resume->generations;
    evaluations = resume->evaluations;
  }
  while (!optimizer.done() && !stop.cancelled()) {
    const auto start = std::chrono::steady_clock::now();
    const int generation = optimizer.generation();
    const std::vector<qea::Candidate>& batch = optimizer.ask();

    std::vector<Task> tasks;
    tasks.reserve(batch.size());
    for (const auto& candidate : batch) {
      tasks.push_back(
          {candidate.index, candidate.values,
           derive_seed(run_seed, static_cast<std::uint64_t>(generation), candidate.index)});
    }
    std::vector<TaskResult> results;
    try {
      results = evaluator.evaluate(tasks, stop);
    } catch (const Cancelled&) {
      // The batch is incomplete: nothing of it is committed, and a resume computes this
      // generation again from the optimiser state committed before it.
      break;
    }
    if (std::any_of(results.begin(), results.end(), [](const TaskResult& result) {
          return result.evaluation.status == EvalStatus::cancelled;
        })) {
      throw std::logic_error(evaluator.description() + " returned an abandoned evaluation");
    }

    store::GenerationRecord record;
    record.generation = generation;
    std::vector<double> fitness;
    fitness.reserve(results.size());
    double sum = 0.0;
    for (std::size_t i = 0; i < results.size(); ++i) {
      fitness.push_back(results[i].evaluation.fitness);
      sum += results[i].evaluation.fitness;
      record.evaluations.push_back({generation, batch[i].index, batch[i].values,
                                    qea::to_bit_text(batch[i].bits), results[i]});
    }
    optimizer.tell(fitness);

    ++generations;
    evaluations += results.size();
    const qea::Solution best = optimizer.best();
    record.best_fitness = best.fitness;
    record.best_values = best.values;
    record.mean_fitness = results.empty() ? 0.0 : sum / static_cast<double>(results.size());
    record.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    record.optimizer_state = optimizer.save();
    store.commit(record, summary_of(optimizer, problem, generations, evaluations, "running"));
    if (progress) {
      progress->report({generation, best.fitness, record.mean_fitness, results.size(),
                        record.wall_time_s, evaluator.workers()});
    }
  }
  if (progress) progress->finish();
  store::RunSummary summary = summary_of(optimizer, problem, generations, evaluations,
                                         optimizer.done() ? "finished" : "interrupted");
  store.finish(summary);
  return summary;
}

}  // namespace evocpg

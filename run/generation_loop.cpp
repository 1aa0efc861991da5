#include "run/generation_loop.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "core/eval/seeding.hpp"

namespace evocpg {

bool run_generations(Optimizer& optimizer, Evaluator& evaluator, std::uint64_t run_seed,
                     std::span<GenerationObserver* const> observers, const Cancellation& stop) {
  while (!optimizer.done() && !stop.cancelled()) {
    const auto start = std::chrono::steady_clock::now();
    const int generation = optimizer.generation();
    // A copy: an optimiser may reuse the batch's storage once it is told.
    const std::vector<Candidate> batch = optimizer.ask();

    std::vector<Task> tasks;
    tasks.reserve(batch.size());
    for (const auto& candidate : batch) {
      tasks.push_back(
          {candidate.index, candidate.values,
           derive_seed(run_seed, static_cast<std::uint64_t>(generation), candidate.index),
           generation, -1});
    }
    std::vector<TaskResult> results;
    try {
      results = evaluator.evaluate(tasks, stop);
    } catch (const Cancelled&) {
      break;
    }
    if (std::any_of(results.begin(), results.end(), [](const TaskResult& result) {
          return result.evaluation.status == EvalStatus::cancelled;
        })) {
      throw std::logic_error(evaluator.description() + " returned an abandoned evaluation");
    }

    std::vector<double> fitness;
    fitness.reserve(results.size());
    double sum = 0.0;
    for (const TaskResult& result : results) {
      fitness.push_back(result.evaluation.fitness);
      sum += result.evaluation.fitness;
    }
    optimizer.tell(fitness);
    const double mean = results.empty() ? 0.0 : sum / static_cast<double>(results.size());

    const GenerationOutcome outcome{
        generation,
        batch,
        results,
        optimizer,
        mean,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
        evaluator.workers(),
        evaluator.last_batch_stats()};
    for (GenerationObserver* observer : observers) observer->generation_done(outcome);
  }
  return optimizer.done();
}

}  // namespace evocpg

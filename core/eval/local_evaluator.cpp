#include "core/eval/local_evaluator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

namespace evocpg {

TaskResult evaluate_task(const Objective& objective, const Task& task,
                         const Cancellation& cancellation) {
  const auto start = std::chrono::steady_clock::now();
  TaskResult result;
  try {
    result.evaluation =
        task.part < 0
            ? evaluate_whole(objective, task.values, task.seed, task.generation, cancellation)
            : objective.evaluate_part(task.values, task.seed, task.generation, task.part,
                                      cancellation);
    if (std::isnan(result.evaluation.fitness) &&
        result.evaluation.status != EvalStatus::cancelled) {
      result.evaluation = {objective.failure_fitness(), EvalStatus::failed,
                           "the objective returned NaN", result.evaluation.metrics};
    }
  } catch (const Cancelled& e) {
    result.evaluation = {objective.failure_fitness(), EvalStatus::cancelled, e.what(), {}};
  } catch (const std::exception& e) {
    result.evaluation = {objective.failure_fitness(), EvalStatus::failed, e.what(), {}};
  }
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

LocalEvaluator::LocalEvaluator(const Objective& objective, int jobs)
    : LocalEvaluator(objective, jobs == 1 ? nullptr : std::make_shared<EvaluationThreads>(jobs)) {}

LocalEvaluator::LocalEvaluator(const Objective& objective,
                               std::shared_ptr<EvaluationThreads> threads)
    : objective_(objective), threads_(std::move(threads)), jobs_(threads_ ? threads_->size() : 1) {}

std::vector<TaskResult> LocalEvaluator::evaluate(const std::vector<Task>& tasks,
                                                 const Cancellation& cancellation) {
  std::vector<TaskResult> results(tasks.size());
  // Written by the one thread that ran the task, read once the batch is over.
  std::vector<char> finished(tasks.size(), 0);
  const auto evaluate_one = [&](std::size_t i, int thread) {
    results[i] = evaluate_task(objective_, tasks[i], cancellation);
    results[i].worker = "local/" + std::to_string(thread);
    finished[i] = results[i].evaluation.status != EvalStatus::cancelled ? 1 : 0;
  };
  if (threads_) {
    threads_->run(tasks.size(), evaluate_one, cancellation);
  } else {
    for (std::size_t i = 0; i < tasks.size() && !cancellation.cancelled(); ++i) evaluate_one(i, 0);
  }
  if (std::find(finished.begin(), finished.end(), 0) != finished.end()) throw Cancelled();
  BatchStats stats;
  std::set<std::string> threads_seen;
  for (const TaskResult& result : results) {
    stats.evaluation_s += result.wall_time_s;
    threads_seen.insert(result.worker);
  }
  stats.workers_seen = static_cast<int>(threads_seen.size());
  last_stats_ = stats;
  return results;
}

std::string LocalEvaluator::description() const {
  return "local (" + std::to_string(jobs_) + (jobs_ == 1 ? " thread)" : " threads)");
}

}  // namespace evocpg

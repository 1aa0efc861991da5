#pragma once

#include <memory>

#include "core/eval/evaluation_threads.hpp"
#include "core/eval/evaluator.hpp"
#include "core/eval/objective.hpp"

namespace evocpg {

// Evaluates a batch on threads of this process: its own, or threads shared with other
// evaluators (and so with other runs). Each task's result depends only on the task, so the
// batch's results are bit-identical for every number and sharing of threads.
class LocalEvaluator final : public Evaluator {
 public:
  // On `jobs` threads of its own; jobs == 0 means one per hardware core, and with one job the
  // tasks run on the calling thread.
  LocalEvaluator(const Objective& objective, int jobs);
  LocalEvaluator(const Objective& objective, std::shared_ptr<EvaluationThreads> threads);

  std::vector<TaskResult> evaluate(const std::vector<Task>& tasks,
                                   const Cancellation& cancellation) override;
  // Evaluation time and the threads that produced results; a pool in this process sends,
  // queues and collects nothing, so the rest is zero.
  BatchStats last_batch_stats() const override { return last_stats_; }
  std::string description() const override;
  int workers() const override { return jobs_; }

 private:
  const Objective& objective_;
  std::shared_ptr<EvaluationThreads> threads_;  // null: the calling thread
  int jobs_;
  BatchStats last_stats_;
};

// Runs one task, turning an exception into a `failed` evaluation (never a crash). An
// evaluation abandoned through `cancellation` has status `cancelled`.
TaskResult evaluate_task(const Objective& objective, const Task& task,
                         const Cancellation& cancellation);

}  // namespace evocpg

#pragma once

#include "core/eval/evaluator.hpp"
#include "core/eval/objective.hpp"

namespace evocpg {

// Evaluates a batch on `jobs` threads of this process. Each task's result depends only on
// the task, so the batch's results are bit-identical for every number of threads.
class LocalEvaluator final : public Evaluator {
 public:
  // jobs == 0 means one thread per hardware core.
  LocalEvaluator(const Objective& objective, int jobs);

  std::vector<TaskResult> evaluate(const std::vector<Task>& tasks,
                                   const Cancellation& cancellation) override;
  // Evaluation time and the threads that produced results; a pool in this process sends,
  // queues and collects nothing, so the rest is zero.
  BatchStats last_batch_stats() const override { return last_stats_; }
  std::string description() const override;
  int workers() const override { return jobs_; }

 private:
  const Objective& objective_;
  int jobs_;
  BatchStats last_stats_;
};

// Runs one task, turning an exception into a `failed` evaluation (never a crash). An
// evaluation abandoned through `cancellation` has status `cancelled`.
TaskResult evaluate_task(const Objective& objective, const Task& task,
                         const Cancellation& cancellation);

}  // namespace evocpg

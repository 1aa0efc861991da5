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
  std::string description() const override;
  int workers() const override { return jobs_; }

 private:
  const Objective& objective_;
  int jobs_;
};

// Runs one task, turning an exception into a `failed` evaluation (never a crash). An
// evaluation abandoned through `cancellation` has status `cancelled`.
TaskResult evaluate_task(const Objective& objective, const Task& task,
                         const Cancellation& cancellation);

}  // namespace evocpg

#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/eval/evaluator.hpp"
#include "core/eval/objective.hpp"

namespace evocpg {

// Hands out each part of every candidate's evaluation (Objective::parts: a walk per
// disturbance scenario) as a task of its own, so that P candidates of K parts fill P * K
// workers, and combines each candidate's parts in the master, in part order: the bits of
// evaluating the candidate whole in one place. A candidate's result records the sum of its
// parts' wall times and the workers that computed them.
class PartEvaluator final : public Evaluator {
 public:
  PartEvaluator(std::unique_ptr<Evaluator> parts, const Objective& objective);

  std::vector<TaskResult> evaluate(const std::vector<Task>& tasks,
                                   const Cancellation& cancellation) override;
  BatchStats last_batch_stats() const override { return parts_->last_batch_stats(); }
  std::string description() const override;
  int workers() const override { return parts_->workers(); }

 private:
  std::unique_ptr<Evaluator> parts_;
  const Objective& objective_;
};

}  // namespace evocpg

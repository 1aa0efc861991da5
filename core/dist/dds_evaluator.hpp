#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/dist/dds_evaluator_options.hpp"
#include "core/eval/evaluator.hpp"

namespace evocpg::dist {

// The master side of distributed evaluation (README, Distributed evaluation). It announces the
// run (effective config and its hash) and sends each task to an `evocpg worker` that has
// joined, at most `slots` at a time per worker, so faster workers pull more. Workers that
// crash, hang or leave have their tasks re-queued; a task lost on max_attempts distinct
// workers that had started it (each worker announces a task before evaluating it) is FAILED
// with the objective's failure fitness. Results come back in task order
// and, evaluations being pure, bit-identical to LocalEvaluator's.
class DdsEvaluator final : public Evaluator {
 public:
  // `config` is the effective config workers rebuild the objective from; `failure_fitness`
  // is that objective's penalty for a task no worker could finish.
  DdsEvaluator(const config::Config& config, double failure_fitness, DdsEvaluatorOptions options);
  ~DdsEvaluator() override;
  DdsEvaluator(const DdsEvaluator&) = delete;
  DdsEvaluator& operator=(const DdsEvaluator&) = delete;

  std::vector<TaskResult> evaluate(const std::vector<Task>& tasks,
                                   const Cancellation& cancellation) override;
  // Timestamps of the scheduler's events and the master's time in sending and collecting.
  BatchStats last_batch_stats() const override;
  std::string description() const override;
  int workers() const override;  // workers currently in the run; safe from any thread

  const std::string& run_id() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace evocpg::dist

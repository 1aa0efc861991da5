#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/dds/dds_evaluator_options.hpp"
#include "core/dds/dds_pool.hpp"
#include "core/eval/evaluator.hpp"

namespace evocpg::dds {

// The master side of distributed evaluation for one run (README, Distributed evaluation). It
// announces the run (effective config and its hash) in a pool of workers and sends each task
// to a worker that has joined it, at most `slots` at a time per worker over the pool's runs,
// so faster workers pull more. Workers that crash, hang or leave have their tasks
// re-queued; a task lost on max_attempts distinct workers that had started it (each worker
// announces a task before evaluating it) is FAILED with the objective's failure fitness.
// Results come back in task order and, evaluations being pure, bit-identical to
// LocalEvaluator's.
class DdsEvaluator final : public Evaluator {
 public:
  // `config` is the effective config workers rebuild the objective from; `failure_fitness`
  // is that objective's penalty for a task no worker could finish. Without `pool` the run
  // has a pool of its own.
  DdsEvaluator(const config::Config& config, double failure_fitness, DdsEvaluatorOptions options,
               std::shared_ptr<DdsPool> pool = nullptr);
  ~DdsEvaluator() override;
  DdsEvaluator(const DdsEvaluator&) = delete;
  DdsEvaluator& operator=(const DdsEvaluator&) = delete;

  std::vector<TaskResult> evaluate(const std::vector<Task>& tasks,
                                   const Cancellation& cancellation) override;
  // Timestamps of the scheduler's events and the master's time in sending and collecting.
  BatchStats last_batch_stats() const override;
  std::string description() const override;
  int workers() const override;  // workers currently in the run; safe from any thread

  const std::string& run_id() const { return run_.id; }
  const std::string& pool_id() const { return pool_->id(); }

 private:
  std::shared_ptr<DdsPool> pool_;
  DdsPool::OpenRun run_;
  int domain_;
};

}  // namespace evocpg::dds

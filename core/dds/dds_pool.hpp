#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/dds/dds_evaluator_options.hpp"
#include "core/eval/evaluator.hpp"

namespace evocpg::dds {

// The master side of distributed evaluation for every run of one process: one participant,
// one set of endpoints per worker and one count of each worker's slots, shared by the runs
// of a command, at once or one after another (the points of a sweep, the seeds of an
// experiment). A worker joins the pool once and each run as it is announced; a run ending
// costs the workers nothing but its objective. Each run keeps its own failure policy (a
// TaskScheduler), and a worker's free slots go to the run whose batch is oldest, so that
// generations finish in the order they began; backups only take workers no run has a
// queued task for.
//
// No thread of its own: one of the runs waiting in evaluate() drives the pool (takes what
// arrived, runs every run's timeouts, dispatches) until its own batch is done, and hands
// over to another waiting run. Results that arrive while the driver waits are taken, and the
// next tasks sent, on Cyclone's receive thread, which saves a thread wake-up per task.
class DdsPool {
 public:
  // The pool's part of `options`: domain, dds_config, security and lease_s.
  explicit DdsPool(const DdsEvaluatorOptions& options);
  ~DdsPool();
  DdsPool(const DdsPool&) = delete;
  DdsPool& operator=(const DdsPool&) = delete;

  const std::string& id() const;
  // Whether a run with these options can use this pool (the same domain, configuration,
  // security and lease).
  bool serves(const DdsEvaluatorOptions& options) const;

  // Announces a run of `config` to the workers. `options` gives the run's failure policy,
  // min_workers and event callback. Events reach the callback on the run's own thread: as
  // they happen while that thread drives the pool, otherwise when it next wakes in
  // evaluate().
  struct OpenRun {
    std::string id;
    std::shared_ptr<const std::atomic<int>> workers;  // in the run now; read from any thread
  };
  OpenRun open_run(const config::Config& config, double failure_fitness,
                   const DdsEvaluatorOptions& options);
  // The run is over: the workers drop it and whatever of it they still hold.
  void close_run(const std::string& run_id);

  // DdsEvaluator's operations for one run.
  std::vector<TaskResult> evaluate(const std::string& run_id, const std::vector<Task>& tasks,
                                   const Cancellation& cancellation);
  BatchStats last_batch_stats(const std::string& run_id) const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace evocpg::dds

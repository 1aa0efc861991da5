#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/eval/cancellation.hpp"
#include "core/eval/evaluation.hpp"

namespace evocpg {

struct Task {
  std::size_t index = 0;  // position in the batch; results come back in this order
  std::vector<double> values;
  std::uint64_t seed = 0;
  int generation = 0;  // of the candidate, for the objectives whose parts depend on it
  // One part of the candidate's evaluation (Objective::parts), or the whole of it: -1.
  int part = -1;
};

struct TaskResult {
  Evaluation evaluation;
  double wall_time_s = 0.0;
  std::string worker;  // who computed it, for the record; never part of the result's value
};

// A worker whose result of a task another computation contradicted (evaluator.verify): it
// computes nothing more of the run, and its results of the batch are computed again.
struct WorkerQuarantine {
  std::string worker;
  std::size_t task = 0;  // index in the batch of the task that gave it away
  std::string detail;    // what differed
};

// Where the wall time of one batch went, and which workers were quarantined in it, for the
// record like TaskResult's wall time and worker: never part of a result, and free to differ
// between two evaluations of the same batch. Times are seconds; summed ones add up over
// tasks, so with several workers they exceed the batch's wall time.
struct BatchStats {
  double dispatch_s = 0.0;    // the master sending tasks
  double queueing_s = 0.0;    // summed over sendings a worker began: sent until it began
  double evaluation_s = 0.0;  // summed over accepted results: the worker's evaluation time
  double collection_s = 0.0;  // the master taking and decoding results
  int workers_seen = 0;       // distinct workers that returned an accepted result
  int tasks_resent = 0;       // sendings beyond each task's first, backups excluded
  int backups_sent = 0;       // second copies of slow tasks sent to idle workers
  int backups_won = 0;        // backups whose result was accepted before the original's
  std::vector<WorkerQuarantine> quarantines;  // workers quarantined during the batch
};

// Evaluates a batch of candidates of one objective. Implementations (a local thread pool,
// the DDS master) differ in where the work runs, never in what it returns.
class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // Once `cancellation` is cancelled no further task is started and the running ones are
  // abandoned; the call then throws Cancelled unless every task already had its result.
  virtual std::vector<TaskResult> evaluate(const std::vector<Task>& tasks,
                                           const Cancellation& cancellation) = 0;
  // Of the last evaluate() that returned; all zero before the first.
  virtual BatchStats last_batch_stats() const = 0;
  virtual std::string description() const = 0;
  virtual int workers() const = 0;
};

}  // namespace evocpg

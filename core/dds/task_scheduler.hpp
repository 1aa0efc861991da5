#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "core/dds/dds_event.hpp"
#include "core/dds/task_losses.hpp"
#include "core/eval/evaluator.hpp"

namespace evocpg::dds {

// The failure policy of distributed evaluation (docs/design.md, Failure policy), apart from
// the transport: which worker gets which task, what a lost, hung or late worker costs, when a
// task is given up. It sees workers and tasks as names and numbers and time only as the
// `now` it is told, so every rule can be tested without DDS, processes or waiting. The DDS
// master feeds it what arrives and sends what it dispatches.
struct SchedulerPolicy {
  int max_attempts = 3;  // distinct workers that started a task may lose it before it fails
  // A worker holding tasks that returns nothing for max(timeout_min_s, timeout_factor x the
  // longest evaluation seen so far) is taken as hung; before any evaluation has been seen the
  // limit is initial_timeout_s.
  double timeout_factor = 10.0;
  double timeout_min_s = 2.0;
  double initial_timeout_s = 60.0;
  double failure_fitness = 0.0;  // the objective's penalty for a task given up
  // Once nothing is queued, a worker with nothing of the run in flight gets a second copy of
  // the longest-running task (or one waiting behind another on a busy worker) that the copy
  // is expected to finish first, each worker's speed being its recent median evaluation; or
  // of one that has run for more than backup_after x the median evaluation of the batch so
  // far (a stalled worker): MapReduce's backup tasks.
  // The first result wins. A task that has been lost on a worker that started it gets no
  // copy (it may be what kills workers), and a stalled one waits at least stall_min_s, by
  // when a crashed worker is known to be lost: a crash then costs the crashed worker only.
  bool backups = true;
  double backup_after = 2.0;
  double stall_min_s = 2.0;
};

// What a batch cost beyond one sending per task, for the record.
struct BatchCounts {
  int resent = 0;        // sendings after the first of a task, backups and verifications excluded
  int backups_sent = 0;  // second copies of straggling tasks
  int backups_won = 0;   // tasks whose accepted result was the backup's
  int verifications_sent = 0;  // second computations of chosen results on another worker
  int checked_in_master = 0;   // results the master computed: no other worker, or a mismatch
};

// The worker a result computed in the master is recorded with.
inline constexpr std::string_view master_worker = "master";

// A task the master must compute itself (TaskScheduler::take_master_checks).
struct MasterCheck {
  std::size_t task = 0;       // index in the batch
  std::uint64_t task_id = 0;  // what master_result() is told
};

// One sending of a task to a worker.
struct Dispatch {
  std::string worker;
  std::size_t task = 0;       // index in the batch
  std::uint64_t task_id = 0;  // unique within the run
  std::uint32_t attempt = 0;  // with task_id, tells the current result from late ones
};

class TaskScheduler {
 public:
  using Clock = std::chrono::steady_clock;
  using EventSink = std::function<void(const DdsEvent&)>;

  // `run_id` only labels the log lines.
  TaskScheduler(SchedulerPolicy policy, std::string run_id, EventSink on_event);

  // --- workers ---
  // A worker joins with the tasks it accepts at once; it is fed once it is matched (its task
  // reader is connected: a task sent before would be lost).
  void join(const std::string& worker, std::uint32_t slots, Clock::time_point now);
  void set_matched(const std::string& worker, bool matched, Clock::time_point now);
  // The worker is gone: `worker_left` (a clean exit) or `worker_lost` (its lease expired). Its
  // tasks go back to the queue, as attempts against those it had started.
  void remove(const std::string& worker, DdsEventKind why, const std::string& detail,
              Clock::time_point now);
  bool has_worker(const std::string& worker) const { return workers_.contains(worker); }
  int workers() const { return static_cast<int>(workers_.size()); }
  int matched_workers() const;

  // --- batches ---
  // Queues tasks 0..size-1 under fresh task ids (ids never repeat within a run). A task
  // marked in `verify` (evaluator.verify; none when it is empty) is done only once a second
  // computation agrees with its first result: on another worker, or in the master when no
  // other worker is in the run. When two computations differ, the master computes the task,
  // and each worker whose result differs from the master's is quarantined: removed from the
  // run for good, its tasks in flight re-queued, and its results of the batch that nobody
  // confirmed computed again.
  void start_batch(std::size_t size, std::vector<bool> verify = {});
  std::size_t remaining() const { return remaining_; }
  // The batch's results in task order, once remaining() is 0.
  std::vector<TaskResult> take_results() { return std::move(results_); }
  // Gives up the batch: nothing more is sent, and whatever still arrives for it is late.
  void abandon_batch();
  const BatchCounts& batch_counts() const { return counts_; }

  // --- what the workers say ---
  // The worker announces that it begins evaluating (task id, attempt).
  void started(const std::string& worker, std::uint64_t task_id, std::uint32_t attempt,
               Clock::time_point now);
  // A result of (task id, attempt) from `worker`, decoded into `result`, or `unreadable`
  // with why it could not be decoded (then it counts as a loss of a started task).
  void result(const std::string& worker, std::uint64_t task_id, std::uint32_t attempt,
              TaskResult result, Clock::time_point now);
  void unreadable_result(const std::string& worker, std::uint64_t task_id, std::uint32_t attempt,
                         const std::string& why, Clock::time_point now);

  // --- verification in the master ---
  // The tasks the master is to compute since the last call, to hand to its own evaluation.
  std::vector<MasterCheck> take_master_checks();
  // What the master computed for `task_id`; ignored when it is of an earlier or abandoned
  // batch.
  void master_result(std::uint64_t task_id, TaskResult result, Clock::time_point now);
  bool quarantined(const std::string& worker) const { return quarantined_.contains(worker); }
  // The workers quarantined during the batch, in order.
  const std::vector<WorkerQuarantine>& batch_quarantines() const { return batch_quarantines_; }

  // --- time ---
  // Workers that owe a result for longer than the task timeout are suspended (fed again
  // once they return anything) and their tasks re-queued.
  void expire(Clock::time_point now);
  // How long until the next worker would time out or a task become due for a backup, at most
  // one second.
  std::chrono::nanoseconds time_to_next_deadline(Clock::time_point now) const;
  std::chrono::nanoseconds task_timeout() const;

  // --- sending ---
  // Hands queued tasks to matched, unsuspended workers with a free slot, round-robin over
  // the workers in id order, until the queue or the slots run out; then backups, if due.
  // `send` transmits one; a false return (the transport could not write) suspends that
  // worker and keeps the task.
  void dispatch(const std::function<bool(const Dispatch&)>& send, Clock::time_point now);
  // The two halves of dispatch: a pool of several runs fills every run's queued tasks into
  // free slots before any run's backups take an idle worker.
  void dispatch_queued(const std::function<bool(const Dispatch&)>& send, Clock::time_point now);
  void dispatch_backups(const std::function<bool(const Dispatch&)>& send, Clock::time_point now);

  // --- slots shared with other runs ---
  // Assignments (abandoned ones included) this run has on `worker`.
  std::size_t held_by(const std::string& worker) const;
  // How many of a worker's slots are taken, when runs share workers: the sum of held_by over
  // the runs of the pool. Without it, only this run's assignments count.
  void set_occupancy(std::function<std::size_t(const std::string& worker)> occupancy) {
    occupancy_ = std::move(occupancy);
  }

 private:
  // An abandoned assignment (the worker timed out, or the batch was given up) still holds
  // the worker's slot: the worker works through it before taking anything new.
  struct Assignment {
    std::uint64_t task_id = 0;  // not a batch index: abandoned ones outlive their batch
    std::uint32_t attempt = 0;
    bool abandoned = false;
    bool started = false;  // the worker announced it began evaluating this one
    bool backup = false;   // the second copy of a task
    Clock::time_point started_at;
  };
  struct Worker {
    std::uint32_t slots = 1;
    bool matched = false;
    bool suspended = false;
    std::vector<Assignment> inflight;
    Clock::time_point last_progress;
    std::deque<double> recent_evaluations_s;  // its latest few, answered or late
    bool owes_progress() const;
    // The median of recent_evaluations_s, once there are enough to tell its speed.
    std::optional<double> typical_evaluation_s() const;
  };
  struct Progress {
    std::uint32_t sendings = 0;  // the attempt number of the latest sending
    std::uint32_t copies = 0;    // assignments in flight that may still answer for it
    bool backed_up = false;
    TaskLosses losses;
    bool done = false;
    // Verification: a chosen task's first result waits for a second computation.
    bool verify = false;
    bool verifying = false;  // the first result is in (from first_worker)
    bool verification_sent = false;
    bool in_master = false;     // handed to the master, whose result settles it
    bool confirmed = false;     // done with a result another computation agreed with
    std::string accepted_from;  // the worker of the final result
    std::string first_worker;
    std::uint32_t first_attempt = 0;
    bool first_backup = false;
    TaskResult first;
    std::string second_worker;  // whose result differed from the first
    TaskResult second;
  };

  // Takes (task id, attempt) out of the worker's flight; false (and a dropped result) when
  // it is not there or no longer counts. `backup`: whether it was a task's second copy.
  bool settle(const std::string& worker, std::uint64_t task_id, std::uint32_t attempt,
              Clock::time_point now, std::size_t& task, bool& backup);
  // An assignment of `task` is gone without an answer: with no other copy in flight, the task
  // goes back to the queue (or fails).
  void lost(std::size_t task, const std::string& worker, bool started, const std::string& why,
            Clock::time_point now);
  // The other copies of an answered task will only be late.
  void abandon_copies(std::uint64_t task_id);
  // The task's result is final: `worker`'s of `attempt`.
  void finish(std::size_t task, const std::string& worker, std::uint32_t attempt, TaskResult result,
              bool backup, Clock::time_point now);
  // What a result of a task chosen for verification does: the first waits for a second
  // computation, the second settles it or calls the master in.
  void verification_result(std::size_t task, const std::string& worker, std::uint32_t attempt,
                           TaskResult result, bool backup, Clock::time_point now);
  void hand_to_master(std::size_t task, const std::string& why, Clock::time_point now);
  // Queued verifications no worker but their first one could take go to the master.
  void hand_unverifiable_to_master(Clock::time_point now);
  // A final result nobody confirmed, of a worker now quarantined: computed again.
  void reopen(std::size_t task);
  // Whether `worker` may compute `task`: never the second computation of its own result.
  bool may_take(const std::string& worker, std::size_t task) const;
  void quarantine(const std::string& worker, std::size_t task, const std::string& detail,
                  Clock::time_point now);
  // What may be sent to the worker now: nothing when it is unmatched or suspended; all its
  // slots when it is idle.
  std::size_t free_slots(const std::string& id, const Worker& worker) const;
  // An unanswered original of the current batch with no copy yet.
  bool may_back_up(const Assignment& assignment) const;
  // How long a task runs before it is taken as stalled.
  double stall_limit_s(double batch_median_s) const;
  // The median evaluation of the batch so far; none before any result.
  std::optional<double> batch_median_s() const;
  // Whether a copy of `original` (running on `holder`) on `idle` now is worth it.
  bool worth_a_copy(const Assignment& original, const Worker& holder, const Worker& idle,
                    double batch_median_s, Clock::time_point now) const;
  std::size_t index_of(std::uint64_t task_id) const {
    return static_cast<std::size_t>(task_id - first_task_id_);
  }
  void emit(DdsEventKind kind, const std::string& worker, std::uint64_t task_id,
            std::uint32_t attempt, const std::string& detail, Clock::time_point now) const;

  SchedulerPolicy policy_;
  std::string run_id_;
  EventSink on_event_;
  std::map<std::string, Worker> workers_;
  std::uint64_t first_task_id_ = 0;
  std::uint64_t next_task_id_ = 1;
  std::vector<Progress> progress_;
  std::vector<TaskResult> results_;
  std::deque<std::size_t> queue_;
  std::size_t remaining_ = 0;
  double longest_evaluation_s_ = 0.0;
  bool evaluations_seen_ = false;
  std::vector<double> batch_evaluations_s_;  // of the accepted results of the batch
  // Their median, computed once per new result rather than at every wake-up of the master.
  mutable std::optional<double> batch_median_s_;
  BatchCounts counts_;
  std::function<std::size_t(const std::string&)> occupancy_;
  std::vector<MasterCheck> master_checks_;  // not yet taken
  std::set<std::string> quarantined_;       // for the rest of the run
  std::vector<WorkerQuarantine> batch_quarantines_;
};

}  // namespace evocpg::dds

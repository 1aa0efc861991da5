#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>

namespace evocpg::dds {

// What the master did and why, one event at a time: for logs, tests and benchmarks that
// need to know when a worker joined, a task was re-queued or a result was dropped.
enum class DdsEventKind {
  worker_joined,
  worker_refused,    // protocol version or build differs; never fed
  worker_left,       // disposed its state: a clean exit
  worker_lost,       // its liveliness lease expired: crash, kill or lost network
  worker_timed_out,  // alive but made no progress within the task timeout (hung)
  task_sent,
  backup_sent,      // a second copy of a straggling task to an idle worker: never an attempt
  task_started,     // the worker announced that it begins evaluating the task
  task_requeued,    // lost on a worker that had started it: an attempt against the task
  task_returned,    // lost on a worker that had not started it: back to the queue, no attempt
  task_failed,      // lost on evaluator.max_attempts distinct workers that had started it
  result_accepted,  // detail "backup" when the backup copy answered first
  result_dropped,   // late, duplicate or from a worker no longer in the run
  // evaluator.verify (TaskScheduler::start_batch):
  verification_queued,  // the first result of a chosen task is in; a second computation waits
  master_check,         // the master computes the task: no other worker, or results differ
  result_verified,      // a second computation agreed; worker: who made it ("master")
  result_mismatch,      // two workers' results differ; detail: which and how
  worker_quarantined,   // its result differed from the master's: nothing more of the run
};

std::string_view to_string(DdsEventKind kind);

struct DdsEvent {
  DdsEventKind kind;
  std::string worker_id;
  std::uint64_t task_id = 0;
  std::uint32_t attempt = 0;
  std::string detail;
  std::chrono::steady_clock::time_point time;
};

}  // namespace evocpg::dds

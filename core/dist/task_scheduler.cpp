#include "core/dist/task_scheduler.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <utility>

#include "core/dist/duration.hpp"

namespace evocpg::dist {

bool TaskScheduler::Worker::owes_progress() const {
  return std::any_of(inflight.begin(), inflight.end(),
                     [](const Assignment& a) { return !a.abandoned; });
}

TaskScheduler::TaskScheduler(SchedulerPolicy policy, std::string run_id, EventSink on_event)
    : policy_(policy), run_id_(std::move(run_id)), on_event_(std::move(on_event)) {}

// --- workers -------------------------------------------------------------------------------

void TaskScheduler::join(const std::string& worker, std::uint32_t slots, Clock::time_point now) {
  if (workers_.contains(worker)) return;
  Worker joined;
  joined.slots = slots;
  joined.last_progress = now;
  workers_.emplace(worker, std::move(joined));
}

void TaskScheduler::set_matched(const std::string& worker, bool matched, Clock::time_point now) {
  const auto found = workers_.find(worker);
  if (found == workers_.end()) return;
  // The timeout counts from when tasks can reach the worker, not from when it was seen.
  if (matched && !found->second.matched) found->second.last_progress = now;
  found->second.matched = matched;
}

void TaskScheduler::remove(const std::string& worker, DdsEventKind why, const std::string& detail,
                           Clock::time_point now) {
  const auto found = workers_.find(worker);
  if (found == workers_.end()) return;
  std::size_t requeued = 0;
  for (const Assignment& assignment : found->second.inflight) {
    if (assignment.abandoned) continue;
    requeue(index_of(assignment.task_id), worker, assignment.started, detail, now);
    ++requeued;
  }
  spdlog::log(why == DdsEventKind::worker_left ? spdlog::level::info : spdlog::level::warn,
              "run {}: worker {} {}; {} of its tasks re-queued", run_id_, worker,
              why == DdsEventKind::worker_left ? "left" : "lost (" + detail + ")", requeued);
  workers_.erase(found);
  emit(why, worker, 0, 0, detail, now);
}

int TaskScheduler::matched_workers() const {
  return static_cast<int>(std::count_if(workers_.begin(), workers_.end(),
                                        [](const auto& entry) { return entry.second.matched; }));
}

// --- batches -------------------------------------------------------------------------------

void TaskScheduler::start_batch(std::size_t size) {
  // Task ids never repeat within a run, so a result of an earlier batch is recognised as
  // late whatever its index.
  first_task_id_ = next_task_id_;
  next_task_id_ += size;
  progress_.assign(size, {});
  results_.assign(size, {});
  queue_.clear();
  for (std::size_t i = 0; i < size; ++i) queue_.push_back(i);
  remaining_ = size;
}

void TaskScheduler::abandon_batch() {
  for (auto& [id, worker] : workers_) {
    for (Assignment& assignment : worker.inflight) assignment.abandoned = true;
  }
  queue_.clear();
}

// --- what the workers say ------------------------------------------------------------------

// A notice of an assignment no longer in flight (answered, abandoned, of a worker that left)
// changes nothing: that assignment has been settled already.
void TaskScheduler::started(const std::string& worker, std::uint64_t task_id, std::uint32_t attempt,
                            Clock::time_point now) {
  const auto found = workers_.find(worker);
  if (found == workers_.end()) return;
  for (Assignment& assignment : found->second.inflight) {
    if (assignment.task_id != task_id || assignment.attempt != attempt) continue;
    if (assignment.abandoned || assignment.started) return;
    assignment.started = true;
    emit(DdsEventKind::task_started, worker, task_id, attempt, "", now);
    return;
  }
}

bool TaskScheduler::settle(const std::string& worker, std::uint64_t task_id, std::uint32_t attempt,
                           Clock::time_point now, std::size_t& task) {
  const auto drop = [&](const std::string& why) {
    spdlog::debug("run {}: dropped result of task {} attempt {} from {}: {}", run_id_, task_id,
                  attempt, worker, why);
    emit(DdsEventKind::result_dropped, worker, task_id, attempt, why, now);
    return false;
  };
  const auto found = workers_.find(worker);
  if (found == workers_.end()) return drop("from a worker no longer in the run");
  Worker& sender = found->second;
  const auto assignment = std::find_if(
      sender.inflight.begin(), sender.inflight.end(),
      [&](const Assignment& a) { return a.task_id == task_id && a.attempt == attempt; });
  if (assignment == sender.inflight.end()) return drop("not an assignment in flight");
  const Assignment answered = *assignment;
  sender.inflight.erase(assignment);
  // Any answer, even a late one, shows the worker is alive and working through its queue.
  sender.last_progress = now;
  sender.suspended = false;
  if (answered.abandoned) return drop("late: the task was re-queued after a timeout");
  // Not abandoned, so it belongs to the current batch.
  task = index_of(answered.task_id);
  if (progress_[task].done) return drop("duplicate");
  return true;
}

void TaskScheduler::result(const std::string& worker, std::uint64_t task_id, std::uint32_t attempt,
                           TaskResult result, Clock::time_point now) {
  std::size_t task = 0;
  if (!settle(worker, task_id, attempt, now, task)) return;
  longest_evaluation_s_ = std::max(longest_evaluation_s_, result.wall_time_s);
  evaluations_seen_ = true;
  results_[task] = std::move(result);
  progress_[task].done = true;
  --remaining_;
  emit(DdsEventKind::result_accepted, worker, task_id, attempt, "", now);
}

void TaskScheduler::unreadable_result(const std::string& worker, std::uint64_t task_id,
                                      std::uint32_t attempt, const std::string& why,
                                      Clock::time_point now) {
  std::size_t task = 0;
  if (!settle(worker, task_id, attempt, now, task)) return;
  requeue(task, worker, true, "unreadable result: " + why, now);
}

// `started`: whether the worker had announced it began the task; only then is the loss an
// attempt against the task.
void TaskScheduler::requeue(std::size_t task, const std::string& worker, bool started,
                            const std::string& why, Clock::time_point now) {
  Progress& progress = progress_[task];
  if (progress.done) return;
  const bool attempt_lost = progress.losses.record(worker, started, why);
  const std::uint64_t task_id = first_task_id_ + task;
  if (attempt_lost && progress.losses.exhausted(policy_.max_attempts)) {
    TaskResult& failed = results_[task];
    failed.evaluation = {
        policy_.failure_fitness, EvalStatus::failed, progress.losses.failure_reason(), {}};
    failed.worker = "";
    progress.done = true;
    --remaining_;
    spdlog::warn("run {}: task {} FAILED: {}", run_id_, task_id, failed.evaluation.reason);
    emit(DdsEventKind::task_failed, worker, task_id, progress.sendings, failed.evaluation.reason,
         now);
    return;
  }
  // To the front: a generation ends with its slowest task, so retries go first.
  queue_.push_front(task);
  emit(attempt_lost ? DdsEventKind::task_requeued : DdsEventKind::task_returned, worker, task_id,
       progress.sendings, why, now);
}

// --- time ----------------------------------------------------------------------------------

std::chrono::nanoseconds TaskScheduler::task_timeout() const {
  return to_duration(evaluations_seen_ ? std::max(policy_.timeout_min_s,
                                                  policy_.timeout_factor * longest_evaluation_s_)
                                       : policy_.initial_timeout_s);
}

void TaskScheduler::expire(Clock::time_point now) {
  const auto timeout = task_timeout();
  for (auto& [id, worker] : workers_) {
    if (!worker.owes_progress() || now - worker.last_progress < timeout) continue;
    const std::string why =
        fmt::format("no result for {:.3g} s (timeout {:.3g} s)",
                    std::chrono::duration<double>(now - worker.last_progress).count(),
                    std::chrono::duration<double>(timeout).count());
    spdlog::warn("run {}: worker {} looks hung: {}; re-queueing its tasks", run_id_, id, why);
    worker.suspended = true;
    emit(DdsEventKind::worker_timed_out, id, 0, 0, why, now);
    for (Assignment& assignment : worker.inflight) {
      if (assignment.abandoned) continue;
      assignment.abandoned = true;
      requeue(index_of(assignment.task_id), id, assignment.started, why, now);
    }
  }
}

std::chrono::nanoseconds TaskScheduler::time_to_next_deadline(Clock::time_point now) const {
  std::chrono::nanoseconds wait = std::chrono::seconds(1);
  const auto timeout = task_timeout();
  for (const auto& [id, worker] : workers_) {
    if (!worker.owes_progress()) continue;
    wait = std::min(wait, std::chrono::duration_cast<std::chrono::nanoseconds>(
                              worker.last_progress + timeout - now));
  }
  return std::max(wait, std::chrono::nanoseconds(0));
}

// --- sending -------------------------------------------------------------------------------

void TaskScheduler::dispatch(const std::function<bool(const Dispatch&)>& send,
                             Clock::time_point now) {
  bool sent = true;
  while (!queue_.empty() && sent) {
    sent = false;
    for (auto& [id, worker] : workers_) {
      if (queue_.empty()) break;
      if (!worker.matched || worker.suspended || worker.inflight.size() >= worker.slots) continue;
      const std::size_t task = queue_.front();
      Progress& progress = progress_[task];
      const Dispatch sending{id, task, first_task_id_ + task, progress.sendings + 1};
      if (!send(sending)) {
        // A transport blocks only when the worker stopped acknowledging; its lease or the
        // timeout will settle what happened to it.
        worker.suspended = true;
        continue;
      }
      queue_.pop_front();
      progress.sendings = sending.attempt;
      if (!worker.owes_progress()) worker.last_progress = now;
      worker.inflight.push_back({sending.task_id, sending.attempt, false, false});
      emit(DdsEventKind::task_sent, id, sending.task_id, sending.attempt, "", now);
      sent = true;
    }
  }
}

void TaskScheduler::emit(DdsEventKind kind, const std::string& worker, std::uint64_t task_id,
                         std::uint32_t attempt, const std::string& detail,
                         Clock::time_point now) const {
  if (on_event_) on_event_({kind, worker, task_id, attempt, detail, now});
}

}  // namespace evocpg::dist

#include "core/dds/task_scheduler.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <tuple>
#include <utility>

#include "core/dds/duration.hpp"
#include "core/dds/verification.hpp"

namespace evocpg::dds {

namespace {

// How many recent evaluations tell a worker's speed.
constexpr std::size_t kSpeedSamples = 16;
constexpr std::size_t kSpeedSamplesNeeded = 3;

double median(std::vector<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace

bool TaskScheduler::Worker::owes_progress() const {
  return std::any_of(inflight.begin(), inflight.end(),
                     [](const Assignment& a) { return !a.abandoned; });
}

std::optional<double> TaskScheduler::Worker::typical_evaluation_s() const {
  if (recent_evaluations_s.size() < kSpeedSamplesNeeded) return std::nullopt;
  return median({recent_evaluations_s.begin(), recent_evaluations_s.end()});
}

TaskScheduler::TaskScheduler(SchedulerPolicy policy, std::string run_id, EventSink on_event)
    : policy_(policy), run_id_(std::move(run_id)), on_event_(std::move(on_event)) {}

// --- workers -------------------------------------------------------------------------------

void TaskScheduler::join(const std::string& worker, std::uint32_t slots, Clock::time_point now) {
  if (workers_.contains(worker) || quarantined_.contains(worker)) return;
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
    lost(index_of(assignment.task_id), worker, assignment.started, detail, now);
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

void TaskScheduler::start_batch(std::size_t size, std::vector<bool> verify) {
  // Task ids never repeat within a run, so a result of an earlier batch is recognised as
  // late whatever its index.
  first_task_id_ = next_task_id_;
  next_task_id_ += size;
  progress_.assign(size, {});
  results_.assign(size, {});
  queue_.clear();
  for (std::size_t i = 0; i < size; ++i) {
    queue_.push_back(i);
    progress_[i].verify = i < verify.size() && verify[i];
  }
  remaining_ = size;
  batch_evaluations_s_.clear();
  batch_median_s_.reset();
  counts_ = {};
  master_checks_.clear();
  batch_quarantines_.clear();
}

void TaskScheduler::abandon_batch() {
  for (auto& [id, worker] : workers_) {
    for (Assignment& assignment : worker.inflight) assignment.abandoned = true;
  }
  queue_.clear();
  // What the master still computes for the batch is only late.
  master_checks_.clear();
  for (Progress& progress : progress_) progress.in_master = false;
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
    assignment.started_at = now;
    emit(DdsEventKind::task_started, worker, task_id, attempt, "", now);
    return;
  }
}

bool TaskScheduler::settle(const std::string& worker, std::uint64_t task_id, std::uint32_t attempt,
                           Clock::time_point now, std::size_t& task, bool& backup) {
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
  if (answered.abandoned) {
    return drop("late: the task was re-queued after a timeout, or its other copy answered");
  }
  // Not abandoned, so it belongs to the current batch.
  task = index_of(answered.task_id);
  backup = answered.backup;
  if (progress_[task].done) return drop("duplicate");
  return true;
}

void TaskScheduler::result(const std::string& worker, std::uint64_t task_id, std::uint32_t attempt,
                           TaskResult result, Clock::time_point now) {
  // Even a late answer tells how fast the worker is.
  if (const auto sender = workers_.find(worker); sender != workers_.end()) {
    auto& recent = sender->second.recent_evaluations_s;
    recent.push_back(result.wall_time_s);
    if (recent.size() > kSpeedSamples) recent.pop_front();
  }
  std::size_t task = 0;
  bool backup = false;
  if (!settle(worker, task_id, attempt, now, task, backup)) return;
  longest_evaluation_s_ = std::max(longest_evaluation_s_, result.wall_time_s);
  evaluations_seen_ = true;
  batch_evaluations_s_.push_back(result.wall_time_s);
  batch_median_s_.reset();
  progress_[task].copies = 0;
  abandon_copies(task_id);
  if (progress_[task].verify) {
    verification_result(task, worker, attempt, std::move(result), backup, now);
  } else {
    finish(task, worker, attempt, std::move(result), backup, now);
  }
}

void TaskScheduler::finish(std::size_t task, const std::string& worker, std::uint32_t attempt,
                           TaskResult result, bool backup, Clock::time_point now) {
  Progress& progress = progress_[task];
  results_[task] = std::move(result);
  progress.done = true;
  progress.accepted_from = worker;
  --remaining_;
  if (backup) ++counts_.backups_won;
  emit(DdsEventKind::result_accepted, worker, first_task_id_ + task, attempt,
       backup ? "backup" : "", now);
}

void TaskScheduler::verification_result(std::size_t task, const std::string& worker,
                                        std::uint32_t attempt, TaskResult result, bool backup,
                                        Clock::time_point now) {
  Progress& progress = progress_[task];
  const std::uint64_t task_id = first_task_id_ + task;
  if (!progress.verifying) {
    progress.verifying = true;
    progress.first_worker = worker;
    progress.first_attempt = attempt;
    progress.first_backup = backup;
    progress.first = std::move(result);
    // To the front, as a retry: the generation waits for it like for any task.
    queue_.push_front(task);
    emit(DdsEventKind::verification_queued, worker, task_id, attempt, "", now);
    return;
  }
  const std::string difference =
      evaluation_difference(progress.first.evaluation, result.evaluation);
  if (difference.empty()) {
    emit(DdsEventKind::result_verified, worker, task_id, attempt,
         "agrees with " + progress.first_worker, now);
    progress.confirmed = true;
    finish(task, progress.first_worker, progress.first_attempt, std::move(progress.first),
           progress.first_backup, now);
    return;
  }
  const std::string detail = fmt::format("{} and {} computed different results: {}",
                                         progress.first_worker, worker, difference);
  spdlog::warn("run {}: task {}: {}; the master computes it", run_id_, task_id, detail);
  emit(DdsEventKind::result_mismatch, worker, task_id, attempt, detail, now);
  progress.second_worker = worker;
  progress.second = std::move(result);
  hand_to_master(task, "results differ", now);
}

void TaskScheduler::hand_to_master(std::size_t task, const std::string& why,
                                   Clock::time_point now) {
  progress_[task].in_master = true;
  master_checks_.push_back({task, first_task_id_ + task});
  ++counts_.checked_in_master;
  emit(DdsEventKind::master_check, std::string(master_worker), first_task_id_ + task, 0, why, now);
}

std::vector<MasterCheck> TaskScheduler::take_master_checks() {
  return std::exchange(master_checks_, {});
}

void TaskScheduler::master_result(std::uint64_t task_id, TaskResult result, Clock::time_point now) {
  if (task_id < first_task_id_ || task_id >= first_task_id_ + progress_.size()) return;
  const std::size_t task = index_of(task_id);
  Progress& progress = progress_[task];
  if (progress.done || !progress.in_master) return;
  progress.in_master = false;
  result.worker = master_worker;
  // The master is trusted: whoever disagrees with it computed wrong.
  std::vector<std::pair<std::string, std::string>> wrong;
  const auto compare = [&](const std::string& worker, const TaskResult& theirs) {
    const std::string difference = evaluation_difference(theirs.evaluation, result.evaluation);
    if (!difference.empty()) {
      wrong.emplace_back(worker, fmt::format("task {}: {} (the master's)", task_id, difference));
    }
  };
  if (progress.verifying) compare(progress.first_worker, progress.first);
  if (!progress.second_worker.empty()) compare(progress.second_worker, progress.second);
  const bool first_agrees =
      progress.verifying && (wrong.empty() || wrong.front().first != progress.first_worker);
  progress.confirmed = true;
  emit(DdsEventKind::result_verified, std::string(master_worker), task_id, 0,
       first_agrees ? "agrees with " + progress.first_worker : "", now);
  if (first_agrees) {
    finish(task, progress.first_worker, progress.first_attempt, std::move(progress.first),
           progress.first_backup, now);
  } else {
    finish(task, std::string(master_worker), 0, std::move(result), false, now);
  }
  for (const auto& [worker, detail] : wrong) quarantine(worker, task, detail, now);
}

void TaskScheduler::quarantine(const std::string& worker, std::size_t task,
                               const std::string& detail, Clock::time_point now) {
  if (!quarantined_.insert(worker).second) return;
  batch_quarantines_.push_back({worker, task, detail});
  std::size_t requeued = 0;
  if (const auto found = workers_.find(worker); found != workers_.end()) {
    // Back to the queue as they were: the worker did not crash them.
    for (const Assignment& assignment : found->second.inflight) {
      if (assignment.abandoned) continue;
      lost(index_of(assignment.task_id), worker, false, "its worker was quarantined", now);
      ++requeued;
    }
    workers_.erase(found);
  }
  std::size_t recomputed = 0;
  for (std::size_t t = 0; t < progress_.size(); ++t) {
    Progress& progress = progress_[t];
    if (progress.done && !progress.confirmed && progress.accepted_from == worker) {
      reopen(t);
      ++recomputed;
    } else if (!progress.done && progress.verifying && progress.first_worker == worker &&
               !progress.in_master) {
      // Its first result is void; the second computation, queued or running, is now the
      // first.
      progress.verifying = false;
      progress.first_worker.clear();
      progress.first = {};
      ++recomputed;
    }
  }
  spdlog::warn(
      "run {}: worker {} QUARANTINED for the run: {}; {} of its tasks re-queued, {} of its "
      "results computed again",
      run_id_, worker, detail, requeued, recomputed);
  emit(DdsEventKind::worker_quarantined, worker, first_task_id_ + task, 0, detail, now);
}

void TaskScheduler::reopen(std::size_t task) {
  Progress& progress = progress_[task];
  const bool verify = progress.verify;
  const TaskLosses losses = progress.losses;
  const std::uint32_t sendings = progress.sendings;
  // Attempt numbers go on, so that anything still coming for the task is recognised as late.
  progress = {};
  progress.verify = verify;
  progress.losses = losses;
  progress.sendings = sendings;
  results_[task] = {};
  ++remaining_;
  queue_.push_back(task);
}

void TaskScheduler::abandon_copies(std::uint64_t task_id) {
  for (auto& [id, worker] : workers_) {
    for (Assignment& assignment : worker.inflight) {
      if (assignment.task_id == task_id) assignment.abandoned = true;
    }
  }
}

void TaskScheduler::unreadable_result(const std::string& worker, std::uint64_t task_id,
                                      std::uint32_t attempt, const std::string& why,
                                      Clock::time_point now) {
  std::size_t task = 0;
  bool backup = false;
  if (!settle(worker, task_id, attempt, now, task, backup)) return;
  lost(task, worker, true, "unreadable result: " + why, now);
}

// `started`: whether the worker had announced it began the task; only then is the loss an
// attempt against the task.
void TaskScheduler::lost(std::size_t task, const std::string& worker, bool started,
                         const std::string& why, Clock::time_point now) {
  Progress& progress = progress_[task];
  if (progress.copies > 0) --progress.copies;
  if (progress.done) return;
  if (progress.copies > 0) {
    // The other copy runs on: nothing is lost yet, so a backup never costs an attempt.
    spdlog::debug("run {}: a copy of task {} was lost on {} ({}); its other copy runs on", run_id_,
                  first_task_id_ + task, worker, why);
    return;
  }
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
      lost(index_of(assignment.task_id), id, assignment.started, why, now);
    }
  }
}

std::chrono::nanoseconds TaskScheduler::time_to_next_deadline(Clock::time_point now) const {
  std::chrono::nanoseconds wait = std::chrono::seconds(1);
  const auto timeout = task_timeout();
  // A backup becomes due only for a worker that could take it.
  const bool idle_worker = std::any_of(workers_.begin(), workers_.end(), [this](const auto& entry) {
    return free_slots(entry.first, entry.second) == entry.second.slots;
  });
  // Only a stalled task becomes due with time (a copy expected to win is sent at once).
  const std::optional<double> batch_median =
      policy_.backups && queue_.empty() && idle_worker ? batch_median_s() : std::nullopt;
  for (const auto& [id, worker] : workers_) {
    if (!worker.owes_progress()) continue;
    wait = std::min(wait, std::chrono::duration_cast<std::chrono::nanoseconds>(
                              worker.last_progress + timeout - now));
    if (!batch_median) continue;
    for (const Assignment& assignment : worker.inflight) {
      if (!assignment.started || !may_back_up(assignment)) continue;
      wait = std::min(wait,
                      std::chrono::duration_cast<std::chrono::nanoseconds>(
                          assignment.started_at + to_duration(stall_limit_s(*batch_median)) - now));
    }
  }
  return std::max(wait, std::chrono::nanoseconds(0));
}

// --- sending -------------------------------------------------------------------------------

void TaskScheduler::dispatch(const std::function<bool(const Dispatch&)>& send,
                             Clock::time_point now) {
  dispatch_queued(send, now);
  dispatch_backups(send, now);
}

std::size_t TaskScheduler::held_by(const std::string& worker) const {
  const auto found = workers_.find(worker);
  return found == workers_.end() ? 0 : found->second.inflight.size();
}

std::size_t TaskScheduler::free_slots(const std::string& id, const Worker& worker) const {
  if (!worker.matched || worker.suspended) return 0;
  const std::size_t taken = occupancy_ ? occupancy_(id) : worker.inflight.size();
  return taken >= worker.slots ? 0 : worker.slots - taken;
}

void TaskScheduler::dispatch_queued(const std::function<bool(const Dispatch&)>& send,
                                    Clock::time_point now) {
  bool sent = true;
  while (!queue_.empty() && sent) {
    sent = false;
    for (auto& entry : workers_) {
      const std::string& id = entry.first;
      Worker& worker = entry.second;  // names, not bindings: the lambda below captures `id`
      if (queue_.empty()) break;
      if (free_slots(id, worker) == 0) continue;
      const auto next = std::find_if(queue_.begin(), queue_.end(),
                                     [&](std::size_t task) { return may_take(id, task); });
      if (next == queue_.end()) continue;
      const std::size_t task = *next;
      Progress& progress = progress_[task];
      const Dispatch sending{id, task, first_task_id_ + task, progress.sendings + 1};
      if (!send(sending)) {
        // A transport blocks only when the worker stopped acknowledging; its lease or the
        // timeout will settle what happened to it.
        worker.suspended = true;
        continue;
      }
      queue_.erase(next);
      const bool verification = progress.verifying && !progress.verification_sent;
      if (verification) {
        progress.verification_sent = true;
        ++counts_.verifications_sent;
      } else if (progress.sendings > 0) {
        ++counts_.resent;
      }
      progress.sendings = sending.attempt;
      ++progress.copies;
      if (!worker.owes_progress()) worker.last_progress = now;
      Assignment assignment;
      assignment.task_id = sending.task_id;
      assignment.attempt = sending.attempt;
      worker.inflight.push_back(assignment);
      emit(DdsEventKind::task_sent, id, sending.task_id, sending.attempt,
           verification ? "verification" : "", now);
      sent = true;
    }
  }
  hand_unverifiable_to_master(now);
}

bool TaskScheduler::may_take(const std::string& worker, std::size_t task) const {
  const Progress& progress = progress_[task];
  return !(progress.verifying && progress.first_worker == worker);
}

void TaskScheduler::hand_unverifiable_to_master(Clock::time_point now) {
  for (auto queued = queue_.begin(); queued != queue_.end();) {
    const std::size_t task = *queued;
    const Progress& progress = progress_[task];
    const bool another_worker =
        std::any_of(workers_.begin(), workers_.end(),
                    [&](const auto& entry) { return entry.first != progress.first_worker; });
    if (!progress.verifying || another_worker) {
      ++queued;
      continue;
    }
    queued = queue_.erase(queued);
    hand_to_master(task, "no other worker in the run", now);
  }
}

bool TaskScheduler::may_back_up(const Assignment& assignment) const {
  if (assignment.abandoned || assignment.backup) return false;
  const Progress& progress = progress_[index_of(assignment.task_id)];
  return !progress.done && !progress.backed_up && progress.copies == 1 &&
         progress.losses.attempts_lost() == 0;
}

double TaskScheduler::stall_limit_s(double batch_median_s) const {
  return std::max(policy_.stall_min_s, policy_.backup_after * batch_median_s);
}

std::optional<double> TaskScheduler::batch_median_s() const {
  if (batch_evaluations_s_.empty()) return std::nullopt;
  if (!batch_median_s_) batch_median_s_ = median(batch_evaluations_s_);
  return batch_median_s_;
}

// The copy must be expected to answer first by a tenth of an evaluation, so that equal
// workers never copy each other's tasks; a task past the stall limit is copied whatever the
// estimate (its worker may have stalled, and is no longer typical). A task its worker has
// not begun waits behind the worker's earlier assignments, abandoned ones included.
bool TaskScheduler::worth_a_copy(const Assignment& original, const Worker& holder,
                                 const Worker& idle, double batch_median_s,
                                 Clock::time_point now) const {
  const double holder_s = holder.typical_evaluation_s().value_or(batch_median_s);
  const double idle_s = idle.typical_evaluation_s().value_or(batch_median_s);
  const auto elapsed_s = [&](const Assignment& a) {
    return std::chrono::duration<double>(now - a.started_at).count();
  };
  if (original.started) {
    if (elapsed_s(original) > stall_limit_s(batch_median_s)) return true;
    return idle_s * 1.1 < holder_s - elapsed_s(original);
  }
  double ahead_s = 0.0;
  for (const Assignment& earlier : holder.inflight) {
    if (&earlier == &original) break;
    ahead_s += earlier.started ? std::max(0.0, holder_s - elapsed_s(earlier)) : holder_s;
  }
  return idle_s * 1.1 < ahead_s + holder_s;
}

void TaskScheduler::dispatch_backups(const std::function<bool(const Dispatch&)>& send,
                                     Clock::time_point now) {
  if (!policy_.backups || !queue_.empty() || remaining_ == 0) return;
  const std::optional<double> batch_median = batch_median_s();
  if (!batch_median) return;
  // Tasks with no copy yet: the longest-running first, then those not begun.
  struct Running {
    const Assignment* assignment;
    const Worker* holder;
  };
  std::vector<Running> running;
  for (const auto& [id, worker] : workers_) {
    for (const Assignment& assignment : worker.inflight) {
      if (may_back_up(assignment)) running.push_back({&assignment, &worker});
    }
  }
  if (running.empty()) return;
  std::sort(running.begin(), running.end(), [](const Running& a, const Running& b) {
    const auto key = [](const Assignment& x) {
      return std::tuple(!x.started, x.started ? x.started_at : Clock::time_point{}, x.task_id);
    };
    return key(*a.assignment) < key(*b.assignment);
  });
  std::vector<std::uint64_t> copied;
  for (auto& entry : workers_) {
    const std::string& id = entry.first;
    Worker& worker = entry.second;  // a name, not a binding: the lambda below captures it
    // Idle: a worker with a task in flight (of any run of its pool) is busy, and one of its
    // own slots is meant for prefetching, not for a copy.
    if (free_slots(id, worker) < worker.slots) continue;
    const auto chosen = std::find_if(running.begin(), running.end(), [&](const Running& r) {
      return std::find(copied.begin(), copied.end(), r.assignment->task_id) == copied.end() &&
             may_take(id, index_of(r.assignment->task_id)) &&
             worth_a_copy(*r.assignment, *r.holder, worker, *batch_median, now);
    });
    if (chosen == running.end()) continue;
    const std::size_t task = index_of(chosen->assignment->task_id);
    Progress& progress = progress_[task];
    const Dispatch sending{id, task, first_task_id_ + task, progress.sendings + 1};
    if (!send(sending)) {
      worker.suspended = true;
      continue;
    }
    copied.push_back(sending.task_id);
    progress.sendings = sending.attempt;
    ++progress.copies;
    progress.backed_up = true;
    worker.last_progress = now;
    Assignment copy;
    copy.task_id = sending.task_id;
    copy.attempt = sending.attempt;
    copy.backup = true;
    // The idle worker's flight was empty, so no pointer of `running` points into it.
    worker.inflight.push_back(copy);
    ++counts_.backups_sent;
    emit(DdsEventKind::backup_sent, id, sending.task_id, sending.attempt, "", now);
  }
}

void TaskScheduler::emit(DdsEventKind kind, const std::string& worker, std::uint64_t task_id,
                         std::uint32_t attempt, const std::string& detail,
                         Clock::time_point now) const {
  if (on_event_) on_event_({kind, worker, task_id, attempt, detail, now});
}

}  // namespace evocpg::dds

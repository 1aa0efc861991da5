#include "core/dds/task_scheduler.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <initializer_list>
#include <string>
#include <vector>

namespace evocpg::dds {
namespace {

using namespace std::chrono_literals;
using Clock = TaskScheduler::Clock;

// For a scheduler of a test's own: workers of one slot, joined and matched, and a transport
// that records what is sent.
void join_matched(TaskScheduler& scheduler, std::initializer_list<const char*> workers,
                  Clock::time_point now) {
  for (const char* worker : workers) {
    scheduler.join(worker, 1, now);
    scheduler.set_matched(worker, true, now);
  }
}

auto recorder(std::vector<Dispatch>& sent) {
  return [&sent](const Dispatch& d) {
    sent.push_back(d);
    return true;
  };
}

// The failure policy on a scheduler alone: a fake clock, workers as names, the transport as
// a list of what was sent. Every rule of docs/design.md's failure policy has a test here.
class Scheduler : public ::testing::Test {
 protected:
  Scheduler() : scheduler_(policy(), "test", [this](const DdsEvent& e) { events_.push_back(e); }) {}

  static SchedulerPolicy policy() {
    return {.max_attempts = 3,
            .timeout_factor = 10.0,
            .timeout_min_s = 2.0,
            .initial_timeout_s = 60.0,
            .failure_fitness = 1e6,
            .backups = true,
            .backup_after = 2.0,
            .stall_min_s = 0.25};
  }

  void join(const std::string& worker, std::uint32_t slots = 1) {
    scheduler_.join(worker, slots, now_);
    scheduler_.set_matched(worker, true, now_);
  }

  // Dispatches and returns what was sent this time.
  std::vector<Dispatch> dispatch() {
    std::vector<Dispatch> sent;
    scheduler_.dispatch(
        [&](const Dispatch& d) {
          if (refuse_sending_to_ == d.worker) return false;
          sent.push_back(d);
          return true;
        },
        now_);
    return sent;
  }

  void answer(const Dispatch& d, double fitness, double wall_time_s = 0.1) {
    TaskResult result;
    result.evaluation.fitness = fitness;
    result.wall_time_s = wall_time_s;
    result.worker = d.worker;
    scheduler_.result(d.worker, d.task_id, d.attempt, result, now_);
  }

  void start(const Dispatch& d) { scheduler_.started(d.worker, d.task_id, d.attempt, now_); }

  // Three tasks on two workers: two answer in 0.1 s, the third straggles on "slow", which
  // has run it for 0.3 s (past 2 x the median 0.1 s) when this returns it.
  Dispatch straggle() {
    scheduler_.start_batch(3);
    join("fast");
    join("slow");
    auto sent = dispatch();
    EXPECT_EQ(sent.size(), 2u);
    const Dispatch on_slow = sent[0].worker == "slow" ? sent[0] : sent[1];
    const Dispatch on_fast = sent[0].worker == "fast" ? sent[0] : sent[1];
    start(on_slow);
    start(on_fast);
    now_ += 100ms;
    answer(on_fast, 0.0, 0.1);
    sent = dispatch();  // the third task, to the fast worker
    EXPECT_EQ(sent.size(), 1u);
    start(sent[0]);
    now_ += 100ms;
    answer(sent[0], 0.0, 0.1);
    now_ += 100ms;
    return on_slow;
  }

  int count(DdsEventKind kind) const {
    return static_cast<int>(std::count_if(events_.begin(), events_.end(),
                                          [&](const DdsEvent& e) { return e.kind == kind; }));
  }

  TaskScheduler scheduler_;
  Clock::time_point now_{};
  std::vector<DdsEvent> events_;
  std::string refuse_sending_to_;
};

TEST_F(Scheduler, AWorkerGetsAtMostItsSlotsAndOnlyOnceMatched) {
  scheduler_.start_batch(5);
  scheduler_.join("a", 2, now_);
  EXPECT_TRUE(dispatch().empty()) << "a task sent before the worker's reader matched is lost";
  scheduler_.set_matched("a", true, now_);
  join("b", 1);
  const auto sent = dispatch();
  ASSERT_EQ(sent.size(), 3u);
  EXPECT_EQ(
      std::count_if(sent.begin(), sent.end(), [](const Dispatch& d) { return d.worker == "a"; }),
      2);
  EXPECT_TRUE(dispatch().empty()) << "every slot is taken";
  EXPECT_EQ(sent[0].task, 0u);
  EXPECT_EQ(sent[0].attempt, 1u);
}

TEST_F(Scheduler, AFasterWorkerPullsMoreAndResultsComeBackInTaskOrder) {
  scheduler_.start_batch(4);
  join("fast");
  join("slow");
  auto sent = dispatch();
  ASSERT_EQ(sent.size(), 2u);
  const Dispatch on_slow = sent[0].worker == "slow" ? sent[0] : sent[1];
  Dispatch on_fast = sent[0].worker == "fast" ? sent[0] : sent[1];
  for (int i = 0; i < 2; ++i) {
    answer(on_fast, static_cast<double>(on_fast.task));
    sent = dispatch();
    ASSERT_EQ(sent.size(), 1u);
    EXPECT_EQ(sent[0].worker, "fast");
    on_fast = sent[0];
  }
  answer(on_fast, static_cast<double>(on_fast.task));
  answer(on_slow, static_cast<double>(on_slow.task));
  ASSERT_EQ(scheduler_.remaining(), 0u);
  const auto results = scheduler_.take_results();
  for (std::size_t i = 0; i < results.size(); ++i) {
    EXPECT_EQ(results[i].evaluation.fitness, static_cast<double>(i));
  }
}

TEST_F(Scheduler, ALostWorkersStartedTaskIsAnAttemptAndItsQueuedOneIsNot) {
  scheduler_.start_batch(3);
  join("a", 2);
  const auto sent = dispatch();
  ASSERT_EQ(sent.size(), 2u);
  start(sent[0]);  // the second stays queued on the worker, never begun
  scheduler_.remove("a", DdsEventKind::worker_lost, "silent", now_);
  EXPECT_EQ(count(DdsEventKind::task_requeued), 1);
  EXPECT_EQ(count(DdsEventKind::task_returned), 1);
  EXPECT_EQ(count(DdsEventKind::worker_lost), 1);
  EXPECT_EQ(scheduler_.workers(), 0);
  join("b", 3);
  const auto again = dispatch();
  ASSERT_EQ(again.size(), 3u);
  // Retries go to the front of the queue, each with its next attempt number.
  EXPECT_EQ(again[0].task + again[1].task, sent[0].task + sent[1].task);
  EXPECT_EQ(again[0].attempt, 2u);
  EXPECT_EQ(again[1].attempt, 2u);
  EXPECT_EQ(again[2].attempt, 1u);
}

TEST_F(Scheduler, ATaskLostOnMaxAttemptsDistinctStartedWorkersFailsWithThePenalty) {
  scheduler_.start_batch(1);
  for (const std::string worker : {"a", "b", "c"}) {
    join(worker);
    const auto sent = dispatch();
    ASSERT_EQ(sent.size(), 1u) << worker;
    start(sent[0]);
    scheduler_.remove(worker, DdsEventKind::worker_lost, "crashed", now_);
  }
  ASSERT_EQ(scheduler_.remaining(), 0u);
  const auto results = scheduler_.take_results();
  EXPECT_EQ(results[0].evaluation.status, EvalStatus::failed);
  EXPECT_EQ(results[0].evaluation.fitness, 1e6);
  EXPECT_EQ(results[0].evaluation.reason, "lost on 3 workers: a: crashed; b: crashed; c: crashed");
  EXPECT_EQ(count(DdsEventKind::task_failed), 1);
}

TEST_F(Scheduler, TheSameWorkerLosingATaskTwiceIsOneAttempt) {
  scheduler_.start_batch(1);
  for (int round = 0; round < 4; ++round) {
    join("a");
    const auto sent = dispatch();
    ASSERT_EQ(sent.size(), 1u);
    start(sent[0]);
    scheduler_.remove("a", DdsEventKind::worker_lost, "crashed", now_);
  }
  EXPECT_EQ(scheduler_.remaining(), 1u);
  EXPECT_EQ(count(DdsEventKind::task_failed), 0);
}

TEST_F(Scheduler, ATaskLostBeforeItStartedNeverFails) {
  scheduler_.start_batch(1);
  for (const std::string worker : {"a", "b", "c", "d", "e"}) {
    join(worker);
    ASSERT_EQ(dispatch().size(), 1u);
    scheduler_.remove(worker, DdsEventKind::worker_left, "left the run", now_);
  }
  EXPECT_EQ(scheduler_.remaining(), 1u);
  EXPECT_EQ(count(DdsEventKind::task_returned), 5);
}

TEST_F(Scheduler, AHungWorkerIsSuspendedAfterTheInitialTimeoutAndFedOnceItAnswers) {
  scheduler_.start_batch(2);
  join("hung");
  const auto sent = dispatch();
  ASSERT_EQ(sent.size(), 1u);
  start(sent[0]);
  EXPECT_EQ(scheduler_.time_to_next_deadline(now_), 1s) << "never more than a second";
  now_ += 59s;
  scheduler_.expire(now_);
  EXPECT_EQ(count(DdsEventKind::worker_timed_out), 0);
  EXPECT_EQ(scheduler_.time_to_next_deadline(now_), 1s);
  now_ += 1s;
  scheduler_.expire(now_);
  EXPECT_EQ(count(DdsEventKind::worker_timed_out), 1);
  EXPECT_EQ(count(DdsEventKind::task_requeued), 1);
  EXPECT_TRUE(dispatch().empty()) << "a suspended worker is not fed";
  // Its answer to the abandoned attempt is late, but shows it alive: it is fed again.
  answer(sent[0], 7.0);
  EXPECT_EQ(count(DdsEventKind::result_dropped), 1);
  const auto next = dispatch();
  ASSERT_EQ(next.size(), 1u);
  EXPECT_EQ(next[0].task, sent[0].task);
  EXPECT_EQ(next[0].attempt, 2u);
}

TEST_F(Scheduler, TheTimeoutFollowsTheLongestEvaluationSeen) {
  scheduler_.start_batch(3);
  join("a");
  auto sent = dispatch();
  answer(sent[0], 1.0, 0.05);
  EXPECT_EQ(scheduler_.task_timeout(), 2s) << "at least timeout_min_s";
  sent = dispatch();
  answer(sent[0], 1.0, 0.5);
  EXPECT_EQ(scheduler_.task_timeout(), 5s) << "timeout_factor x the longest";
  sent = dispatch();
  start(sent[0]);
  now_ += 4900ms;
  EXPECT_EQ(scheduler_.time_to_next_deadline(now_), 100ms);
  scheduler_.expire(now_);
  EXPECT_EQ(count(DdsEventKind::worker_timed_out), 0);
  now_ += 100ms;
  scheduler_.expire(now_);
  EXPECT_EQ(count(DdsEventKind::worker_timed_out), 1);
}

TEST_F(Scheduler, AWorkerWhoseReaderReconnectsIsTimedFromTheReconnection) {
  scheduler_.start_batch(1);
  join("a");
  const auto sent = dispatch();
  ASSERT_EQ(sent.size(), 1u);
  start(sent[0]);
  now_ += 50s;
  scheduler_.set_matched("a", false, now_);
  now_ += 5s;
  scheduler_.set_matched("a", true, now_);
  now_ += 59s;  // 114 s after the task was sent, 59 s after the reader came back
  scheduler_.expire(now_);
  EXPECT_EQ(count(DdsEventKind::worker_timed_out), 0);
  now_ += 1s;
  scheduler_.expire(now_);
  EXPECT_EQ(count(DdsEventKind::worker_timed_out), 1);
}

TEST_F(Scheduler, LateDuplicateAndStrangersResultsAreDropped) {
  scheduler_.start_batch(1);
  join("a");
  join("b");
  const auto first = dispatch();
  ASSERT_EQ(first.size(), 1u);
  Dispatch forged = first[0];
  forged.worker = "stranger";
  answer(forged, 1.0);
  forged = first[0];
  forged.attempt = 9;
  answer(forged, 1.0);
  answer(first[0], 2.0);
  answer(first[0], 3.0);
  EXPECT_EQ(count(DdsEventKind::result_dropped), 3);
  EXPECT_EQ(count(DdsEventKind::result_accepted), 1);
  EXPECT_EQ(scheduler_.take_results()[0].evaluation.fitness, 2.0);
}

TEST_F(Scheduler, AnUnreadableResultIsALossOfAStartedTask) {
  scheduler_.start_batch(1);
  join("a");
  const auto sent = dispatch();
  scheduler_.unreadable_result("a", sent[0].task_id, sent[0].attempt, "bad status", now_);
  EXPECT_EQ(count(DdsEventKind::task_requeued), 1);
  EXPECT_EQ(events_.back().detail, "unreadable result: bad status");
  const auto again = dispatch();
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].attempt, 2u);
}

TEST_F(Scheduler, AWorkerTheTransportCannotWriteToIsSuspendedAndTheTaskKept) {
  scheduler_.start_batch(1);
  join("a");
  refuse_sending_to_ = "a";
  EXPECT_TRUE(dispatch().empty());
  join("b");
  refuse_sending_to_.clear();
  const auto sent = dispatch();
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].worker, "b");
  EXPECT_EQ(sent[0].attempt, 1u);
}

TEST_F(Scheduler, AnAbandonedBatchLeavesNothingForTheNextOne) {
  scheduler_.start_batch(2);
  join("a", 2);
  const auto old = dispatch();
  ASSERT_EQ(old.size(), 2u);
  scheduler_.abandon_batch();
  scheduler_.start_batch(2);
  EXPECT_TRUE(dispatch().empty()) << "the abandoned tasks still hold the worker's slots";
  answer(old[0], 1.0);
  answer(old[1], 1.0);
  EXPECT_EQ(count(DdsEventKind::result_dropped), 2);
  const auto fresh = dispatch();
  ASSERT_EQ(fresh.size(), 2u);
  EXPECT_GT(fresh[0].task_id, old[1].task_id) << "task ids never repeat within a run";
  EXPECT_EQ(scheduler_.remaining(), 2u);
}

TEST_F(Scheduler, ALeavingWorkersAbandonedTasksAreNotRequeuedTwice) {
  scheduler_.start_batch(1);
  join("a");
  const auto sent = dispatch();
  start(sent[0]);
  now_ += 60s;
  scheduler_.expire(now_);
  ASSERT_EQ(count(DdsEventKind::task_requeued), 1);
  scheduler_.remove("a", DdsEventKind::worker_lost, "silent", now_);
  EXPECT_EQ(count(DdsEventKind::task_requeued), 1);
}

// --- backup tasks ---------------------------------------------------------------------

TEST_F(Scheduler, AnIdleWorkerGetsACopyOfAStragglerAndTheFirstResultWins) {
  const Dispatch original = straggle();
  // The straggler has run past 2 x the median and the stall minimum: a copy for the idle
  // worker.
  EXPECT_EQ(scheduler_.time_to_next_deadline(now_), 0ns) << "the copy is due";
  const auto copies = dispatch();
  ASSERT_EQ(copies.size(), 1u);
  EXPECT_EQ(copies[0].worker, "fast");
  EXPECT_EQ(copies[0].task_id, original.task_id);
  EXPECT_EQ(copies[0].attempt, original.attempt + 1);
  EXPECT_EQ(count(DdsEventKind::backup_sent), 1);
  EXPECT_TRUE(dispatch().empty()) << "a task gets one copy";
  start(copies[0]);
  now_ += 100ms;
  answer(copies[0], 42.0, 0.1);
  ASSERT_EQ(scheduler_.remaining(), 0u);
  EXPECT_EQ(scheduler_.batch_counts().backups_sent, 1);
  EXPECT_EQ(scheduler_.batch_counts().backups_won, 1);
  EXPECT_EQ(scheduler_.batch_counts().resent, 0);
  // The original answers later: dropped, and it never changes the result.
  answer(original, 7.0, 0.4);
  EXPECT_EQ(count(DdsEventKind::result_dropped), 1);
  EXPECT_EQ(scheduler_.take_results()[original.task].evaluation.fitness, 42.0);
  EXPECT_EQ(count(DdsEventKind::task_requeued) + count(DdsEventKind::task_returned), 0);
}

TEST_F(Scheduler, AnOriginalThatAnswersFirstWinsOverItsCopy) {
  const Dispatch original = straggle();
  const auto copies = dispatch();
  ASSERT_EQ(copies.size(), 1u);
  answer(original, 7.0, 0.3);
  ASSERT_EQ(scheduler_.remaining(), 0u);
  EXPECT_EQ(scheduler_.batch_counts().backups_won, 0);
  answer(copies[0], 7.0, 0.1);
  EXPECT_EQ(count(DdsEventKind::result_dropped), 1);
  // The copy's worker is free again for the next batch.
  scheduler_.start_batch(1);
  const auto next = dispatch();
  ASSERT_EQ(next.size(), 2u - 1u);
}

TEST_F(Scheduler, ALostCopyOrOriginalIsNoAttemptWhileTheOtherRuns) {
  const Dispatch original = straggle();
  const auto copies = dispatch();
  ASSERT_EQ(copies.size(), 1u);
  start(copies[0]);
  // The straggler's worker dies: the copy runs on, so nothing is re-queued or counted.
  scheduler_.remove("slow", DdsEventKind::worker_lost, "silent", now_);
  EXPECT_EQ(count(DdsEventKind::task_requeued) + count(DdsEventKind::task_returned), 0);
  EXPECT_EQ(scheduler_.remaining(), 1u);
  // Then the copy's worker dies too: now the task was lost, once, on a worker that had
  // started it.
  scheduler_.remove("fast", DdsEventKind::worker_lost, "silent", now_);
  EXPECT_EQ(count(DdsEventKind::task_requeued), 1);
  join("third");
  const auto again = dispatch();
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].task_id, original.task_id);
  start(again[0]);
  // A task lost on a worker that had started it may be what kills workers: no copy of it.
  join("fourth");
  now_ += 10s;
  EXPECT_TRUE(dispatch().empty());
  answer(again[0], 5.0, 0.1);
  ASSERT_EQ(scheduler_.remaining(), 0u);
  EXPECT_EQ(scheduler_.take_results()[original.task].evaluation.status, EvalStatus::ok);
  EXPECT_EQ(scheduler_.batch_counts().resent, 1);
}

TEST_F(Scheduler, NoCopyWhileTasksAreQueuedOrBeforeATaskStraggles) {
  scheduler_.start_batch(4);
  join("a");
  join("b");
  auto sent = dispatch();
  ASSERT_EQ(sent.size(), 2u);
  start(sent[0]);
  start(sent[1]);
  now_ += 100ms;
  answer(sent[1], 0.0, 0.1);
  now_ += 10s;  // sent[0] straggles, but a task is still queued: it goes to b, not a copy
  sent = dispatch();
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(count(DdsEventKind::backup_sent), 0);
  start(sent[0]);
  now_ += 100ms;
  answer(sent[0], 0.0, 0.1);
  sent = dispatch();  // the last task
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(count(DdsEventKind::backup_sent), 0) << "b is busy with the last task";
}

// A worker's speed is the median of its recent evaluations: a task just begun on a worker
// known to be four times slower is copied at once, but equal workers never copy each other.
TEST_F(Scheduler, ACopyGoesAtOnceForATaskOnAKnownSlowWorkerAndNeverBetweenEqualOnes) {
  join("fast");
  join("slow");
  const auto answer_all = [&](const std::vector<Dispatch>& sent, double fast_s, double slow_s) {
    for (const Dispatch& d : sent) {
      start(d);
      answer(d, 0.0, d.worker == "fast" ? fast_s : slow_s);
    }
  };
  for (int i = 0; i < 3; ++i) {  // three batches teach the scheduler both speeds
    scheduler_.start_batch(2);
    answer_all(dispatch(), 0.1, 0.4);
  }
  scheduler_.start_batch(3);
  auto sent = dispatch();
  ASSERT_EQ(sent.size(), 2u);
  const Dispatch on_slow = sent[0].worker == "slow" ? sent[0] : sent[1];
  const Dispatch on_fast = sent[0].worker == "fast" ? sent[0] : sent[1];
  start(on_fast);
  now_ += 100ms;
  answer(on_fast, 0.0, 0.1);
  sent = dispatch();  // the last task to fast
  ASSERT_EQ(sent.size(), 1u);
  start(on_slow);  // slow only now begins its task: 0.4 s to go, against 0.1 s on fast
  start(sent[0]);
  now_ += 100ms;
  answer(sent[0], 0.0, 0.1);
  const auto copies = dispatch();
  ASSERT_EQ(copies.size(), 1u);
  EXPECT_EQ(copies[0].task_id, on_slow.task_id);

  // Two equal workers: a task that has run a little longer than its twin is not copied.
  TaskScheduler equal(policy(), "equal", {});
  join_matched(equal, {"a", "b"}, now_);
  std::vector<Dispatch> equal_sent;
  const auto send = recorder(equal_sent);
  TaskResult result;
  result.wall_time_s = 0.1;
  for (int i = 0; i < 3; ++i) {
    equal.start_batch(2);
    equal_sent.clear();
    equal.dispatch(send, now_);
    for (const Dispatch& d : equal_sent) {
      equal.started(d.worker, d.task_id, d.attempt, now_);
      equal.result(d.worker, d.task_id, d.attempt, result, now_);
    }
  }
  equal.start_batch(2);
  equal_sent.clear();
  equal.dispatch(send, now_);
  ASSERT_EQ(equal_sent.size(), 2u);
  for (const Dispatch& d : equal_sent) equal.started(d.worker, d.task_id, d.attempt, now_);
  now_ += 150ms;  // between 1 and 2 medians
  equal.result(equal_sent[1].worker, equal_sent[1].task_id, equal_sent[1].attempt, result, now_);
  equal_sent.clear();
  equal.dispatch(send, now_);
  EXPECT_TRUE(equal_sent.empty()) << "a copy on an equal worker would finish later";
}

// A task prefetched by a busy worker waits behind its running one: an idle worker takes a
// copy at once, before the busy worker has begun it.
TEST_F(Scheduler, ATaskWaitingBehindAnotherOnABusyWorkerIsCopiedToAnIdleOne) {
  scheduler_.start_batch(3);
  join("busy", 2);
  join("idle", 1);
  auto sent = dispatch();
  ASSERT_EQ(sent.size(), 3u);
  std::vector<Dispatch> on_busy;
  Dispatch on_idle;
  for (const Dispatch& d : sent) {
    if (d.worker == "busy") {
      on_busy.push_back(d);
    } else {
      on_idle = d;
    }
  }
  ASSERT_EQ(on_busy.size(), 2u);
  start(on_idle);
  now_ += 100ms;
  start(on_busy[0]);  // just begun: the second waits a whole evaluation behind it
  answer(on_idle, 0.0, 0.1);
  const auto copies = dispatch();
  ASSERT_EQ(copies.size(), 1u);
  EXPECT_EQ(copies[0].worker, "idle");
  EXPECT_EQ(copies[0].task_id, on_busy[1].task_id) << "the one not begun, not the running one";
  start(copies[0]);
  answer(copies[0], 3.0, 0.1);
  answer(on_busy[0], 2.0, 0.1);
  ASSERT_EQ(scheduler_.remaining(), 0u);
  EXPECT_EQ(scheduler_.batch_counts().backups_won, 1);
  // The busy worker's copy, now abandoned, is never started as an attempt nor answered as one.
  start(on_busy[1]);
  answer(on_busy[1], 3.0, 0.1);
  EXPECT_EQ(count(DdsEventKind::result_dropped), 1);
}

TEST(SchedulerBackups, NoneWhenTurnedOff) {
  SchedulerPolicy policy;
  policy.backups = false;
  TaskScheduler scheduler(policy, "test", {});
  Clock::time_point now{};
  scheduler.start_batch(2);
  join_matched(scheduler, {"a", "b"}, now);
  std::vector<Dispatch> sent;
  const auto send = recorder(sent);
  scheduler.dispatch(send, now);
  ASSERT_EQ(sent.size(), 2u);
  for (const Dispatch& d : sent) scheduler.started(d.worker, d.task_id, d.attempt, now);
  now += 100ms;
  TaskResult result;
  result.wall_time_s = 0.1;
  scheduler.result(sent[1].worker, sent[1].task_id, sent[1].attempt, result, now);
  now += 10s;
  scheduler.dispatch(send, now);
  EXPECT_EQ(sent.size(), 2u);
}

// Runs of one pool count a worker's slots together: what another run holds there is taken,
// for queued tasks and for backups alike.
TEST_F(Scheduler, SlotsHeldByAnotherRunOfThePoolAreTaken) {
  std::size_t held_elsewhere = 1;
  scheduler_.set_occupancy([&](const std::string& worker) {
    return scheduler_.held_by(worker) + (worker == "busy" ? held_elsewhere : 0);
  });
  scheduler_.start_batch(3);
  join("busy", 2);
  join("free", 1);
  std::vector<Dispatch> sent = dispatch();
  ASSERT_EQ(sent.size(), 2u) << "one slot of busy's is another run's";
  EXPECT_EQ(
      std::count_if(sent.begin(), sent.end(), [](const Dispatch& d) { return d.worker == "busy"; }),
      1);
  EXPECT_TRUE(dispatch().empty());
  held_elsewhere = 0;  // the other run's task came back
  sent = dispatch();
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].worker, "busy");
}

// evaluator.verify: results computed a second time (TaskScheduler::start_batch).

// The sending of `task` among `sent`.
Dispatch of_task(const std::vector<Dispatch>& sent, std::size_t task) {
  const auto found =
      std::find_if(sent.begin(), sent.end(), [&](const Dispatch& d) { return d.task == task; });
  EXPECT_NE(found, sent.end()) << "task " << task << " was not sent";
  return found == sent.end() ? Dispatch{} : *found;
}

// What the master computed.
TaskResult verified_result(double fitness, const std::string& worker) {
  TaskResult result;
  result.evaluation.fitness = fitness;
  result.worker = worker;
  return result;
}

TEST_F(Scheduler, VerifyAChosenResultWaitsForAnotherWorkerToAgree) {
  scheduler_.start_batch(1, {true});
  join("a");
  join("b");
  const auto first = dispatch();
  ASSERT_EQ(first.size(), 1u);
  answer(first[0], 2.5);
  EXPECT_EQ(scheduler_.remaining(), 1u) << "one computation is not enough";
  const auto second = dispatch();
  ASSERT_EQ(second.size(), 1u);
  EXPECT_NE(second[0].worker, first[0].worker) << "never its own result's second computation";
  EXPECT_GT(second[0].attempt, first[0].attempt);
  answer(second[0], 2.5);
  ASSERT_EQ(scheduler_.remaining(), 0u);
  const auto results = scheduler_.take_results();
  EXPECT_EQ(results[0].evaluation.fitness, 2.5);
  EXPECT_EQ(results[0].worker, first[0].worker);
  EXPECT_EQ(count(DdsEventKind::result_verified), 1);
  EXPECT_EQ(scheduler_.batch_counts().verifications_sent, 1);
  EXPECT_EQ(scheduler_.batch_counts().resent, 0);
  EXPECT_TRUE(scheduler_.batch_quarantines().empty());
}

TEST_F(Scheduler, VerifyWithoutAnotherWorkerTheMasterComputesIt) {
  scheduler_.start_batch(2, {true, false});
  join("a");
  auto sent = dispatch();
  answer(sent[0], 1.0);
  sent = dispatch();
  ASSERT_EQ(sent.size(), 1u) << "the other task, not the check";
  EXPECT_EQ(sent[0].task, 1u);
  const auto checks = scheduler_.take_master_checks();
  ASSERT_EQ(checks.size(), 1u);
  EXPECT_EQ(checks[0].task, 0u);
  EXPECT_TRUE(scheduler_.take_master_checks().empty()) << "handed over once";
  answer(sent[0], 3.0);
  EXPECT_EQ(scheduler_.remaining(), 1u);
  scheduler_.master_result(checks[0].task_id, verified_result(1.0, ""), now_);
  ASSERT_EQ(scheduler_.remaining(), 0u);
  const auto results = scheduler_.take_results();
  EXPECT_EQ(results[0].worker, "a") << "the master agreed with a";
  EXPECT_EQ(scheduler_.batch_counts().checked_in_master, 1);
  EXPECT_TRUE(scheduler_.batch_quarantines().empty());
}

// b returns a wrong result for the check of a's: the master settles it, b is quarantined,
// and the result of b's nobody confirmed is computed again, by a.
TEST_F(Scheduler, VerifyTheWorkerTheMasterContradictsIsQuarantinedAndItsResultsRedone) {
  scheduler_.start_batch(3, {true, false, false});
  join("a");
  join("b");
  auto sent = dispatch();
  ASSERT_EQ(sent.size(), 2u);
  const Dispatch on_a = of_task(sent, 0);
  ASSERT_EQ(on_a.worker, "a");
  answer(of_task(sent, 1), 7.0);  // b's, unverified
  answer(on_a, 5.0);
  sent = dispatch();
  ASSERT_EQ(sent.size(), 2u);
  EXPECT_EQ(of_task(sent, 2).worker, "a");
  const Dispatch check = of_task(sent, 0);
  EXPECT_EQ(check.worker, "b");
  answer(check, 6.0);  // b lies
  EXPECT_EQ(count(DdsEventKind::result_mismatch), 1);
  const auto checks = scheduler_.take_master_checks();
  ASSERT_EQ(checks.size(), 1u);
  answer(of_task(sent, 2), 9.0);
  scheduler_.master_result(checks[0].task_id, verified_result(5.0, ""), now_);

  EXPECT_TRUE(scheduler_.quarantined("b"));
  EXPECT_FALSE(scheduler_.quarantined("a"));
  EXPECT_FALSE(scheduler_.has_worker("b"));
  ASSERT_EQ(scheduler_.batch_quarantines().size(), 1u);
  EXPECT_EQ(scheduler_.batch_quarantines()[0].worker, "b");
  EXPECT_EQ(scheduler_.batch_quarantines()[0].task, 0u);
  EXPECT_NE(scheduler_.batch_quarantines()[0].detail.find("fitness 6 against 5"), std::string::npos)
      << scheduler_.batch_quarantines()[0].detail;
  EXPECT_EQ(scheduler_.remaining(), 1u) << "b's result of task 1 is computed again";
  join("b");
  EXPECT_FALSE(scheduler_.has_worker("b")) << "quarantined for the rest of the run";
  sent = dispatch();
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].worker, "a");
  EXPECT_EQ(sent[0].task, 1u);
  // What b sends now is dropped.
  answer({"b", sent[0].task, sent[0].task_id, sent[0].attempt}, 8.0);
  answer(sent[0], 7.5);
  ASSERT_EQ(scheduler_.remaining(), 0u);
  const auto results = scheduler_.take_results();
  EXPECT_EQ(results[0].evaluation.fitness, 5.0);
  EXPECT_EQ(results[0].worker, "a");
  EXPECT_EQ(results[1].evaluation.fitness, 7.5);
  EXPECT_EQ(results[1].worker, "a");
  EXPECT_EQ(results[2].evaluation.fitness, 9.0);
}

// a computes wrong; b's check disagrees, the master sides with b: a is quarantined, its
// task in flight goes back to the queue without counting as an attempt, and the master's
// result is kept.
TEST_F(Scheduler, VerifyAWrongFirstResultIsReplacedAndItsWorkersTasksReturned) {
  scheduler_.start_batch(3, {true, false, false});
  join("a");
  join("b");
  auto sent = dispatch();
  const Dispatch on_a = of_task(sent, 0);
  ASSERT_EQ(on_a.worker, "a");
  answer(of_task(sent, 1), 7.0);
  answer(on_a, 5.5);  // wrong
  sent = dispatch();
  const Dispatch held_by_a = of_task(sent, 2);
  ASSERT_EQ(held_by_a.worker, "a");
  scheduler_.started("a", held_by_a.task_id, held_by_a.attempt, now_);
  answer(of_task(sent, 0), 5.0);
  const auto checks = scheduler_.take_master_checks();
  ASSERT_EQ(checks.size(), 1u);
  scheduler_.master_result(checks[0].task_id, verified_result(5.0, ""), now_);
  EXPECT_TRUE(scheduler_.quarantined("a"));
  EXPECT_FALSE(scheduler_.quarantined("b"));
  EXPECT_EQ(count(DdsEventKind::task_returned), 1) << "a's task is no attempt against it";
  EXPECT_EQ(count(DdsEventKind::task_requeued), 0);
  sent = dispatch();
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].worker, "b");
  EXPECT_EQ(sent[0].task, 2u);
  answer(sent[0], 9.0);
  ASSERT_EQ(scheduler_.remaining(), 0u);
  const auto results = scheduler_.take_results();
  EXPECT_EQ(results[0].evaluation.fitness, 5.0);
  EXPECT_EQ(results[0].worker, master_worker);
  EXPECT_EQ(results[1].worker, "b");
  EXPECT_EQ(results[2].worker, "b");
}

TEST_F(Scheduler, VerifyTheMastersResultOfAnAbandonedBatchIsIgnored) {
  scheduler_.start_batch(1, {true});
  join("a");
  answer(dispatch()[0], 1.0);
  dispatch();
  const auto checks = scheduler_.take_master_checks();
  ASSERT_EQ(checks.size(), 1u);
  scheduler_.abandon_batch();
  scheduler_.start_batch(1, {false});
  scheduler_.master_result(checks[0].task_id, verified_result(2.0, ""), now_);
  EXPECT_EQ(scheduler_.remaining(), 1u);
  EXPECT_TRUE(scheduler_.batch_quarantines().empty());
  EXPECT_FALSE(scheduler_.quarantined("a"));
}

}  // namespace
}  // namespace evocpg::dds

#include "core/dist/task_scheduler.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

namespace evocpg::dist {
namespace {

using namespace std::chrono_literals;
using Clock = TaskScheduler::Clock;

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
            .failure_fitness = 1e6};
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

}  // namespace
}  // namespace evocpg::dist

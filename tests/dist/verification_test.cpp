// evaluator.verify on the scheduler alone (a fake clock, workers as names): which results are
// computed a second time, where, and what a disagreement costs the worker that computed wrong.
#include "core/dist/verification.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/dist/task_scheduler.hpp"
#include "core/eval/seeding.hpp"

namespace evocpg::dist {
namespace {

using namespace std::chrono_literals;
using Clock = TaskScheduler::Clock;

TEST(Verification, ChoiceIsTheSeedsAndGrowsWithTheFraction) {
  int at_5 = 0;
  int at_20 = 0;
  constexpr int tasks = 20000;
  for (int i = 0; i < tasks; ++i) {
    const std::uint64_t seed = derive_seed(7, static_cast<std::uint64_t>(i / 100), i % 100);
    const bool low = chosen_for_verification(seed, 0.05);
    const bool high = chosen_for_verification(seed, 0.2);
    EXPECT_EQ(low, chosen_for_verification(seed, 0.05)) << "the same seed, the same choice";
    EXPECT_TRUE(!low || high) << "a task chosen at 5 % is chosen at 20 % too";
    EXPECT_FALSE(chosen_for_verification(seed, 0.0));
    EXPECT_TRUE(chosen_for_verification(seed, 1.0));
    at_5 += low ? 1 : 0;
    at_20 += high ? 1 : 0;
  }
  // Binomial: within five standard deviations of the fraction.
  EXPECT_NEAR(at_5, 0.05 * tasks, 5 * std::sqrt(0.05 * 0.95 * tasks));
  EXPECT_NEAR(at_20, 0.2 * tasks, 5 * std::sqrt(0.2 * 0.8 * tasks));
}

TEST(Verification, ComputationsAgreeBitForBitButForWallTimes) {
  const Evaluation base{1.5, EvalStatus::ok, "", {{"f_p", 0.25}, {"wall_time", 3.0}}};
  Evaluation other = base;
  other.metrics["wall_time"] = 4.0;
  other.metrics["wall_time_physics"] = 1.0;
  EXPECT_TRUE(same_evaluation(base, other)) << evaluation_difference(base, other);
  other.fitness = std::nextafter(base.fitness, 2.0);
  EXPECT_NE(evaluation_difference(base, other).find("fitness"), std::string::npos);
  other = base;
  other.metrics["f_p"] = -0.0 + std::nextafter(0.25, 0.0);
  EXPECT_NE(evaluation_difference(base, other).find("metric f_p"), std::string::npos);
  other = base;
  other.status = EvalStatus::physics_diverged;
  EXPECT_FALSE(same_evaluation(base, other));
  other = base;
  other.metrics.erase("f_p");
  EXPECT_FALSE(same_evaluation(base, other));
  const Evaluation nan{std::numeric_limits<double>::quiet_NaN(), EvalStatus::ok, "", {}};
  EXPECT_TRUE(same_evaluation(nan, nan)) << "the same bits, though NaN != NaN";
}

class VerifyingScheduler : public ::testing::Test {
 protected:
  VerifyingScheduler()
      : scheduler_({.max_attempts = 3,
                    .timeout_factor = 10.0,
                    .timeout_min_s = 2.0,
                    .initial_timeout_s = 60.0,
                    .failure_fitness = 1e6,
                    .backups = false,
                    .backup_after = 2.0,
                    .stall_min_s = 0.25},
                   "test", [this](const DdsEvent& e) { events_.push_back(e); }) {}

  void join(const std::string& worker) {
    scheduler_.join(worker, 1, now_);
    scheduler_.set_matched(worker, true, now_);
  }

  std::vector<Dispatch> dispatch() {
    std::vector<Dispatch> sent;
    scheduler_.dispatch(
        [&](const Dispatch& d) {
          sent.push_back(d);
          return true;
        },
        now_);
    return sent;
  }

  // The sending of `task` among `sent`.
  static Dispatch of_task(const std::vector<Dispatch>& sent, std::size_t task) {
    const auto found =
        std::find_if(sent.begin(), sent.end(), [&](const Dispatch& d) { return d.task == task; });
    EXPECT_NE(found, sent.end()) << "task " << task << " was not sent";
    return found == sent.end() ? Dispatch{} : *found;
  }

  static TaskResult result_of(double fitness, const std::string& worker) {
    TaskResult result;
    result.evaluation.fitness = fitness;
    result.wall_time_s = 0.1;
    result.worker = worker;
    return result;
  }

  void answer(const Dispatch& d, double fitness) {
    now_ += 10ms;
    scheduler_.result(d.worker, d.task_id, d.attempt, result_of(fitness, d.worker), now_);
  }

  int count(DdsEventKind kind) const {
    return static_cast<int>(std::count_if(events_.begin(), events_.end(),
                                          [&](const DdsEvent& e) { return e.kind == kind; }));
  }

  TaskScheduler scheduler_;
  Clock::time_point now_{};
  std::vector<DdsEvent> events_;
};

TEST_F(VerifyingScheduler, AChosenResultWaitsForAnotherWorkerToAgree) {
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

TEST_F(VerifyingScheduler, WithoutAnotherWorkerTheMasterComputesIt) {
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
  scheduler_.master_result(checks[0].task_id, result_of(1.0, ""), now_);
  ASSERT_EQ(scheduler_.remaining(), 0u);
  const auto results = scheduler_.take_results();
  EXPECT_EQ(results[0].worker, "a") << "the master agreed with a";
  EXPECT_EQ(scheduler_.batch_counts().checked_in_master, 1);
  EXPECT_TRUE(scheduler_.batch_quarantines().empty());
}

// b returns a wrong result for the check of a's: the master settles it, b is quarantined,
// and the result of b's nobody confirmed is computed again, by a.
TEST_F(VerifyingScheduler, TheWorkerTheMasterContradictsIsQuarantinedAndItsResultsRedone) {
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
  scheduler_.master_result(checks[0].task_id, result_of(5.0, ""), now_);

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
  scheduler_.result("b", sent[0].task_id, sent[0].attempt, result_of(8.0, "b"), now_);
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
TEST_F(VerifyingScheduler, AWrongFirstResultIsReplacedAndItsWorkersTasksReturned) {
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
  scheduler_.master_result(checks[0].task_id, result_of(5.0, ""), now_);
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

TEST_F(VerifyingScheduler, TheMastersResultOfAnAbandonedBatchIsIgnored) {
  scheduler_.start_batch(1, {true});
  join("a");
  answer(dispatch()[0], 1.0);
  dispatch();
  const auto checks = scheduler_.take_master_checks();
  ASSERT_EQ(checks.size(), 1u);
  scheduler_.abandon_batch();
  scheduler_.start_batch(1, {false});
  scheduler_.master_result(checks[0].task_id, result_of(2.0, ""), now_);
  EXPECT_EQ(scheduler_.remaining(), 1u);
  EXPECT_TRUE(scheduler_.batch_quarantines().empty());
  EXPECT_FALSE(scheduler_.quarantined("a"));
}

}  // namespace
}  // namespace evocpg::dist

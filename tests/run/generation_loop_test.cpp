// The generation loop: what it asks, evaluates, tells and hands the observers, generation by
// generation, and where it stops.
#include "run/generation_loop.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/eval/seeding.hpp"
#include "tests/run/scripted_optimizer.hpp"

namespace evocpg {
namespace {

using testing::ScriptedOptimizer;

// Gives each task the fitness 10 * generation + index + 0.5 (of its values {g, i}), keeps
// every batch it was handed, and runs `during` (given the batch's number) while it evaluates.
class RecordingEvaluator final : public Evaluator {
 public:
  std::vector<TaskResult> evaluate(const std::vector<Task>& tasks,
                                   const Cancellation& cancellation) override {
    batches.push_back(tasks);
    if (during) during(batches.size() - 1);
    if (cancellation.cancelled() && abandon_when_cancelled) throw Cancelled();
    std::vector<TaskResult> results;
    for (const Task& task : tasks) {
      TaskResult result;
      result.evaluation.fitness = 10.0 * task.values.at(0) + task.values.at(1) + 0.5;
      result.evaluation.status = status;
      result.worker = "recorder";
      results.push_back(result);
    }
    stats.workers_seen = static_cast<int>(batches.size());
    return results;
  }
  BatchStats last_batch_stats() const override { return stats; }
  std::string description() const override { return "the recording evaluator"; }
  int workers() const override { return 7; }

  std::vector<std::vector<Task>> batches;
  std::function<void(std::size_t)> during;
  bool abandon_when_cancelled = true;
  EvalStatus status = EvalStatus::ok;
  BatchStats stats;
};

// What an observer saw of one generation, copied while the outcome was alive.
struct Seen {
  int generation = 0;
  std::size_t batch = 0;
  std::vector<double> fitness;
  int optimizer_generation = 0;
  double mean_fitness = 0.0;
  int workers = 0;
  int workers_seen = 0;
};

class Recorder final : public GenerationObserver {
 public:
  explicit Recorder(std::vector<std::string>* order = nullptr, std::string name = "")
      : order_(order), name_(std::move(name)) {}
  void generation_done(const GenerationOutcome& outcome) override {
    Seen s{outcome.generation,
           outcome.batch.size(),
           {},
           outcome.optimizer.generation(),
           outcome.mean_fitness,
           outcome.workers,
           outcome.stats.workers_seen};
    for (const TaskResult& r : outcome.results) s.fitness.push_back(r.evaluation.fitness);
    seen.push_back(s);
    if (order_) order_->push_back(name_ + std::to_string(outcome.generation));
  }
  std::vector<Seen> seen;

 private:
  std::vector<std::string>* order_;
  std::string name_;
};

constexpr std::uint64_t kRunSeed = 42;

TEST(GenerationLoop, AsksEvaluatesAndTellsEachGenerationInTurn) {
  ScriptedOptimizer optimizer(3, 4);
  RecordingEvaluator evaluator;
  Recorder recorder;
  GenerationObserver* observers[] = {&recorder};

  EXPECT_TRUE(run_generations(optimizer, evaluator, kRunSeed, observers, Cancellation::never()));

  ASSERT_EQ(evaluator.batches.size(), 3u);
  for (int g = 0; g < 3; ++g) {
    const std::vector<Task>& tasks = evaluator.batches[static_cast<std::size_t>(g)];
    ASSERT_EQ(tasks.size(), 4u);
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      EXPECT_EQ(tasks[i].index, i);
      EXPECT_EQ(tasks[i].values, (std::vector<double>{double(g), double(i)}));
      EXPECT_EQ(tasks[i].seed, derive_seed(kRunSeed, static_cast<std::uint64_t>(g), i));
      EXPECT_EQ(tasks[i].generation, g);
      EXPECT_EQ(tasks[i].part, -1) << "a task of the loop is a whole candidate";
    }
  }
  // Told the evaluator's fitnesses, in batch order.
  EXPECT_EQ(optimizer.told(),
            (std::vector<std::vector<double>>{
                {0.5, 1.5, 2.5, 3.5}, {10.5, 11.5, 12.5, 13.5}, {20.5, 21.5, 22.5, 23.5}}));
  EXPECT_EQ(optimizer.asks(), 3);
}

TEST(GenerationLoop, ObserversSeeEachGenerationOnceInOrderAfterItWasTold) {
  ScriptedOptimizer optimizer(2, 3);
  RecordingEvaluator evaluator;
  std::vector<std::string> order;
  Recorder first(&order, "a");
  Recorder second(&order, "b");
  GenerationObserver* observers[] = {&first, &second};

  ASSERT_TRUE(run_generations(optimizer, evaluator, kRunSeed, observers, Cancellation::never()));

  EXPECT_THAT(order, ::testing::ElementsAre("a0", "b0", "a1", "b1"));
  ASSERT_EQ(first.seen.size(), 2u);
  for (int g = 0; g < 2; ++g) {
    const Seen& s = first.seen[static_cast<std::size_t>(g)];
    EXPECT_EQ(s.generation, g);
    EXPECT_EQ(s.batch, 3u);
    EXPECT_EQ(s.optimizer_generation, g + 1) << "observed before the optimiser was told";
    EXPECT_EQ(s.workers, 7);
    EXPECT_EQ(s.workers_seen, g + 1) << "not the evaluator's record of this batch";
  }
  EXPECT_EQ(first.seen[0].fitness, (std::vector<double>{0.5, 1.5, 2.5}));
  EXPECT_EQ(first.seen[0].mean_fitness, (0.5 + 1.5 + 2.5) / 3.0);
  EXPECT_EQ(first.seen[1].mean_fitness, (10.5 + 11.5 + 12.5) / 3.0);
}

TEST(GenerationLoop, AnEmptyBatchHasAMeanFitnessOfZero) {
  ScriptedOptimizer optimizer(1, 0);
  RecordingEvaluator evaluator;
  Recorder recorder;
  GenerationObserver* observers[] = {&recorder};
  ASSERT_TRUE(run_generations(optimizer, evaluator, kRunSeed, observers, Cancellation::never()));
  ASSERT_EQ(recorder.seen.size(), 1u);
  EXPECT_EQ(recorder.seen[0].mean_fitness, 0.0);
}

TEST(GenerationLoop, StopsAtTheOptimisersTermination) {
  ScriptedOptimizer optimizer(2, 2);
  RecordingEvaluator evaluator;
  EXPECT_TRUE(run_generations(optimizer, evaluator, kRunSeed, {}, Cancellation::never()));
  EXPECT_EQ(evaluator.batches.size(), 2u);
  EXPECT_EQ(optimizer.asks(), 2) << "asked past its termination";

  // One that is done already is asked nothing.
  RecordingEvaluator second;
  EXPECT_TRUE(run_generations(optimizer, second, kRunSeed, {}, Cancellation::never()));
  EXPECT_TRUE(second.batches.empty());
  EXPECT_EQ(optimizer.asks(), 2);
}

TEST(GenerationLoop, ACancelledStopRunsNoGeneration) {
  ScriptedOptimizer optimizer(3, 2);
  RecordingEvaluator evaluator;
  Recorder recorder;
  GenerationObserver* observers[] = {&recorder};
  Cancellation stop;
  stop.cancel();
  EXPECT_FALSE(run_generations(optimizer, evaluator, kRunSeed, observers, stop));
  EXPECT_EQ(optimizer.asks(), 0);
  EXPECT_TRUE(evaluator.batches.empty());
  EXPECT_TRUE(recorder.seen.empty());
}

TEST(GenerationLoop, ABatchAbandonedOnStopIsNeitherToldNorObserved) {
  ScriptedOptimizer optimizer(5, 2);
  RecordingEvaluator evaluator;
  Cancellation stop;
  evaluator.during = [&](std::size_t batch) {
    if (batch == 2) stop.cancel();
  };
  Recorder recorder;
  GenerationObserver* observers[] = {&recorder};

  EXPECT_FALSE(run_generations(optimizer, evaluator, kRunSeed, observers, stop));

  EXPECT_EQ(evaluator.batches.size(), 3u);
  EXPECT_EQ(optimizer.generation(), 2) << "the optimiser must stay at the last completed one";
  ASSERT_EQ(optimizer.told().size(), 2u);
  ASSERT_EQ(recorder.seen.size(), 2u);
  EXPECT_EQ(recorder.seen.back().generation, 1);
}

TEST(GenerationLoop, ABatchCompletedAsStopCameIsCommittedAndTheLoopEndsAfterIt) {
  ScriptedOptimizer optimizer(5, 2);
  RecordingEvaluator evaluator;
  evaluator.abandon_when_cancelled = false;  // every task already had its result
  Cancellation stop;
  evaluator.during = [&](std::size_t batch) {
    if (batch == 1) stop.cancel();
  };
  Recorder recorder;
  GenerationObserver* observers[] = {&recorder};

  EXPECT_FALSE(run_generations(optimizer, evaluator, kRunSeed, observers, stop));

  EXPECT_EQ(evaluator.batches.size(), 2u) << "a generation started after the stop";
  EXPECT_EQ(optimizer.told().size(), 2u);
  ASSERT_EQ(recorder.seen.size(), 2u);
  EXPECT_EQ(recorder.seen.back().generation, 1);
}

TEST(GenerationLoop, AnAbandonedEvaluationReturnedAsAResultIsALogicErrorNotTold) {
  ScriptedOptimizer optimizer(2, 2);
  RecordingEvaluator evaluator;
  evaluator.status = EvalStatus::cancelled;
  Recorder recorder;
  GenerationObserver* observers[] = {&recorder};
  try {
    run_generations(optimizer, evaluator, kRunSeed, observers, Cancellation::never());
    FAIL() << "an abandoned evaluation was taken for a result";
  } catch (const std::logic_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("the recording evaluator returned an abandoned"));
  }
  EXPECT_TRUE(optimizer.told().empty());
  EXPECT_TRUE(recorder.seen.empty());
}

TEST(GenerationLoop, SeedsDependOnTheRunSeed) {
  ScriptedOptimizer a(1, 2);
  ScriptedOptimizer b(1, 2);
  RecordingEvaluator first;
  RecordingEvaluator second;
  run_generations(a, first, 1, {}, Cancellation::never());
  run_generations(b, second, 2, {}, Cancellation::never());
  ASSERT_EQ(first.batches.size(), 1u);
  ASSERT_EQ(second.batches.size(), 1u);
  EXPECT_NE(first.batches[0][0].seed, second.batches[0][0].seed);
  EXPECT_NE(first.batches[0][0].seed, first.batches[0][1].seed);
}

}  // namespace
}  // namespace evocpg

// Runs side by side on one pool: each gives the run it gives alone, and the driver starts,
// limits and halts them as its contract says.
#include "run/concurrent_runs.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/config/config.hpp"
#include "core/eval/evaluation_threads.hpp"
#include "core/eval/local_evaluator.hpp"
#include "objectives/problem.hpp"
#include "optimizers/optimizer_registry.hpp"
#include "run/evocpg_schema.hpp"
#include "run/generation_loop.hpp"
#include "tests/run/scripted_optimizer.hpp"

namespace evocpg {
namespace {

using namespace std::chrono_literals;

// A run's results: every generation's fitnesses and best, and the optimiser's final state.
struct RunRecord {
  std::vector<std::vector<double>> fitness;
  std::vector<double> best;
  std::string final_state;
  bool done = false;

  bool operator==(const RunRecord&) const = default;
};

class RecordRun final : public GenerationObserver {
 public:
  explicit RecordRun(RunRecord& record) : record_(record) {}
  void generation_done(const GenerationOutcome& outcome) override {
    std::vector<double> fitness;
    for (const TaskResult& r : outcome.results) fitness.push_back(r.evaluation.fitness);
    record_.fitness.push_back(std::move(fitness));
    record_.best.push_back(outcome.optimizer.best().fitness);
  }

 private:
  RunRecord& record_;
};

// Noisy De Jong F4: each evaluation draws from its task's seed, so a run whose tasks were
// seeded or ordered otherwise gives other fitnesses.
config::Config noisy_quartic(int seed) {
  return config::Config::parse(
      "objective: dejong4\ndejong:\n  noise: true\nqea:\n  generations: 6\n", "quartic.yaml",
      {"seed=" + std::to_string(seed)}, evocpg_schema());
}

// One whole run of `config`, on `threads` (or the calling thread when null).
RunRecord whole_run(const config::Config& config, const std::shared_ptr<EvaluationThreads>& threads,
                    const Cancellation& stop) {
  const Problem problem = make_problem(config);
  const std::unique_ptr<Optimizer> optimizer = make_optimizer(config, problem);
  const std::unique_ptr<Evaluator> evaluator =
      threads ? std::make_unique<LocalEvaluator>(*problem.objective, threads)
              : std::make_unique<LocalEvaluator>(*problem.objective, 1);
  RunRecord record;
  RecordRun recorder(record);
  GenerationObserver* observers[] = {&recorder};
  record.done = run_generations(
      *optimizer, *evaluator, static_cast<std::uint64_t>(config.integer("seed")), observers, stop);
  record.final_state = optimizer->save().dump();
  return record;
}

TEST(ConcurrentRuns, EachRunOnASharedPoolEqualsTheSameRunAlone) {
  constexpr std::size_t runs = 4;
  std::vector<RunRecord> alone;
  for (std::size_t i = 0; i < runs; ++i) {
    alone.push_back(
        whole_run(noisy_quartic(static_cast<int>(i) + 1), nullptr, Cancellation::never()));
    ASSERT_TRUE(alone.back().done);
    ASSERT_EQ(alone.back().fitness.size(), 7u);  // generations 0..6
  }
  ASSERT_NE(alone[0].fitness, alone[1].fitness) << "the runs' seeds make no difference";

  const auto threads = std::make_shared<EvaluationThreads>(3);
  std::vector<RunRecord> together(runs);
  run_concurrently(
      runs, [] { return runs; },
      [&](std::size_t index, const Cancellation& halt) {
        together[index] = whole_run(noisy_quartic(static_cast<int>(index) + 1), threads, halt);
      },
      Cancellation::never());

  for (std::size_t i = 0; i < runs; ++i) {
    EXPECT_TRUE(together[i] == alone[i]) << "run " << i << " differs from itself alone";
  }
}

// Counts the jobs running at once.
struct Occupancy {
  std::mutex mutex;
  int running = 0;
  int most = 0;
  std::vector<std::size_t> started;

  void enter(std::size_t index) {
    const std::lock_guard guard(mutex);
    started.push_back(index);
    most = std::max(most, ++running);
  }
  void leave() {
    const std::lock_guard guard(mutex);
    --running;
  }
};

TEST(ConcurrentRuns, StartsTheJobsInIndexOrderNeverMoreThanTheLimitAtOnce) {
  Occupancy occupancy;
  run_concurrently(
      6, [] { return std::size_t{2}; },
      [&](std::size_t index, const Cancellation&) {
        occupancy.enter(index);
        std::this_thread::sleep_for(15ms);
        occupancy.leave();
      },
      Cancellation::never());
  EXPECT_EQ(occupancy.most, 2);
  ASSERT_EQ(occupancy.started.size(), 6u);

  Occupancy one_at_a_time;
  run_concurrently(
      4, [] { return std::size_t{1}; },
      [&](std::size_t index, const Cancellation&) {
        one_at_a_time.enter(index);
        std::this_thread::sleep_for(2ms);
        one_at_a_time.leave();
      },
      Cancellation::never());
  EXPECT_THAT(one_at_a_time.started, ::testing::ElementsAre(0u, 1u, 2u, 3u));
  EXPECT_EQ(one_at_a_time.most, 1);
}

TEST(ConcurrentRuns, ALimitOfZeroStillRunsOneJobAtATime) {
  Occupancy occupancy;
  run_concurrently(
      3, [] { return std::size_t{0}; },
      [&](std::size_t index, const Cancellation&) {
        occupancy.enter(index);
        std::this_thread::sleep_for(2ms);
        occupancy.leave();
      },
      Cancellation::never());
  EXPECT_EQ(occupancy.started.size(), 3u);
  EXPECT_EQ(occupancy.most, 1);
}

TEST(ConcurrentRuns, ALimitThatGrowsWhenAJobEndsStartsMoreAtOnce) {
  std::atomic<std::size_t> allowed{1};
  Occupancy occupancy;
  run_concurrently(
      4, [&] { return allowed.load(); },
      [&](std::size_t index, const Cancellation&) {
        occupancy.enter(index);
        if (index == 0) {
          allowed = 3;  // the pool grew while the first job ran
        } else {
          std::this_thread::sleep_for(30ms);
        }
        occupancy.leave();
      },
      Cancellation::never());
  EXPECT_EQ(occupancy.most, 3);
  EXPECT_EQ(occupancy.started.size(), 4u);
}

TEST(ConcurrentRuns, AStoppedDriverStartsNoJob) {
  Cancellation stop;
  stop.cancel();
  std::atomic<int> started{0};
  run_concurrently(
      3, [] { return std::size_t{3}; }, [&](std::size_t, const Cancellation&) { ++started; }, stop);
  EXPECT_EQ(started.load(), 0);
}

// Waits until `halt` is cancelled; false when it never was within the time a test allows.
bool halted(const Cancellation& halt) {
  const auto limit = std::chrono::steady_clock::now() + 5s;
  while (!halt.cancelled()) {
    if (std::chrono::steady_clock::now() > limit) return false;
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

TEST(ConcurrentRuns, AStopHaltsTheRunningJobsAndStartsNoOther) {
  Cancellation stop;
  std::atomic<bool> first_halted{false};
  std::atomic<int> started{0};
  std::jthread stopper([&] {
    std::this_thread::sleep_for(20ms);
    stop.cancel();
  });
  run_concurrently(
      2, [] { return std::size_t{1}; },
      [&](std::size_t, const Cancellation& halt) {
        ++started;
        first_halted = halted(halt);
      },
      stop);
  EXPECT_TRUE(first_halted.load());
  EXPECT_EQ(started.load(), 1);
}

TEST(ConcurrentRuns, AJobThatThrowsHaltsTheOthersKeepingTheirGenerationsAndIsRethrown) {
  // The second job is a run of many generations, each a few milliseconds long.
  testing::ScriptedOptimizer optimizer(100000, 1);
  class SlowEvaluator final : public Evaluator {
   public:
    std::vector<TaskResult> evaluate(const std::vector<Task>& tasks, const Cancellation&) override {
      std::this_thread::sleep_for(2ms);
      return std::vector<TaskResult>(tasks.size());
    }
    BatchStats last_batch_stats() const override { return {}; }
    std::string description() const override { return "slow"; }
    int workers() const override { return 1; }
  } evaluator;
  bool finished = true;
  try {
    run_concurrently(
        3, [] { return std::size_t{2}; },
        [&](std::size_t index, const Cancellation& halt) {
          if (index == 0) throw std::runtime_error("the first run failed");
          if (index == 1) finished = run_generations(optimizer, evaluator, 1, {}, halt);
          if (index == 2) ADD_FAILURE() << "a job started after another threw";
        },
        Cancellation::never());
    FAIL() << "the job's exception was not rethrown";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "the first run failed");
  }
  EXPECT_FALSE(finished) << "the halted run ran to its end";
  EXPECT_EQ(static_cast<std::size_t>(optimizer.generation()), optimizer.told().size());
}

// A generation as a run of `workers` workers reports it.
void seen_workers(PoolCoverage& coverage, int workers) {
  const testing::ScriptedOptimizer optimizer(1, 0);
  const std::vector<Candidate> batch;
  const std::vector<TaskResult> results;
  coverage.generation_done({0, batch, results, optimizer, 0.0, 0.0, workers, {}});
}

TEST(PoolCoverage, RunsAsManyAtOnceAsWereRequested) {
  PoolCoverage coverage(3, 64, 10);
  EXPECT_EQ(coverage.limit(), 3u);
  seen_workers(coverage, 500);
  EXPECT_EQ(coverage.limit(), 3u);
}

TEST(PoolCoverage, ByDefaultEnoughRunsThatTheirBatchesCoverThePool) {
  EXPECT_EQ(PoolCoverage(0, 8, 4).limit(), 2u);
  EXPECT_EQ(PoolCoverage(0, 9, 4).limit(), 3u);
  EXPECT_EQ(PoolCoverage(0, 1, 20).limit(), 1u);
  EXPECT_EQ(PoolCoverage(0, 0, 0).limit(), 1u) << "no pool and no batch still run one";
}

TEST(PoolCoverage, FollowsThePoolAsWorkersJoinNeverShrinking) {
  PoolCoverage coverage(0, 2, 10);
  EXPECT_EQ(coverage.limit(), 1u);
  seen_workers(coverage, 25);
  EXPECT_EQ(coverage.limit(), 3u);
  seen_workers(coverage, 5);  // a run that saw fewer workers of the same pool
  EXPECT_EQ(coverage.limit(), 3u);
}

}  // namespace
}  // namespace evocpg

#include "objectives/sleep_objective.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <thread>
#include <vector>

#include "core/config/config.hpp"
#include "core/config/config_error.hpp"
#include "core/eval/seeding.hpp"
#include "objectives/problem.hpp"
#include "run/evocpg_schema.hpp"

namespace evocpg {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;
using std::chrono::nanoseconds;

TEST(SleepObjective, DurationIsAPureFunctionOfTheSeedWithinTheBounds) {
  for (const SleepSpread spread : {SleepSpread::kUniform, SleepSpread::kLogUniform}) {
    const SleepSettings settings{20.0, 200.0, spread, 3};
    nanoseconds shortest = nanoseconds::max();
    nanoseconds longest = nanoseconds::min();
    for (std::uint64_t task = 0; task < 5000; ++task) {
      const std::uint64_t seed = derive_seed(1, 0, task);
      const nanoseconds d = sleep_duration(settings, seed);
      EXPECT_EQ(d, sleep_duration(settings, seed));
      EXPECT_GE(d, milliseconds(20));
      EXPECT_LE(d, milliseconds(200));
      shortest = std::min(shortest, d);
      longest = std::max(longest, d);
    }
    // The draws cover the range rather than sitting on one value.
    EXPECT_LT(shortest, milliseconds(25));
    EXPECT_GT(longest, milliseconds(195));
  }
  EXPECT_NE(sleep_duration({}, 1), sleep_duration({}, 2));
  EXPECT_EQ(sleep_duration({5.0, 5.0, SleepSpread::kUniform, 1}, 7), milliseconds(5));
  EXPECT_EQ(sleep_duration({0.0, 0.0, SleepSpread::kUniform, 1}, 7), nanoseconds(0));
}

TEST(SleepObjective, LogUniformPutsHalfTheTasksBelowTheGeometricMean) {
  const SleepSettings settings{10.0, 1000.0, SleepSpread::kLogUniform, 3};
  int below = 0;
  constexpr int kDraws = 4000;
  for (int task = 0; task < kDraws; ++task) {
    if (sleep_duration(settings, derive_seed(3, 1, static_cast<std::uint64_t>(task))) <
        milliseconds(100)) {
      ++below;
    }
  }
  EXPECT_NEAR(static_cast<double>(below) / kDraws, 0.5, 0.05);
}

TEST(SleepObjective, FitnessIsTheSphereOfTheValuesAndSleepsTheDrawnDuration) {
  const SleepObjective objective({1.0, 30.0, SleepSpread::kUniform, 3});
  const std::vector<double> values{1.0, -2.0, 0.5};
  const std::uint64_t seed = derive_seed(9, 4, 2);
  const auto start = Clock::now();
  const Evaluation first = objective.evaluate(values, seed, Cancellation::never());
  const auto elapsed = Clock::now() - start;
  const Evaluation second = objective.evaluate(values, seed, Cancellation::never());
  EXPECT_EQ(first.status, EvalStatus::ok);
  EXPECT_EQ(first.fitness, 5.25);
  EXPECT_EQ(first.fitness, second.fitness);
  EXPECT_EQ(first.metrics, second.metrics);
  const nanoseconds drawn = sleep_duration({1.0, 30.0, SleepSpread::kUniform, 3}, seed);
  EXPECT_EQ(first.metrics.at("sleep_s"), std::chrono::duration<double>(drawn).count());
  EXPECT_GE(elapsed, drawn);
}

// A candidate of several parts records each part's sleep as well as their sum: the lengths of
// the tasks the master handed out.
TEST(SleepObjective, AnEvaluationOfPartsRecordsEachPartsSleep) {
  const SleepSettings settings{1.0, 5.0, SleepSpread::kUniform, 3, 3};
  const SleepObjective objective(settings);
  const std::vector<double> values{1.0, -2.0, 0.5};
  const std::uint64_t seed = derive_seed(9, 4, 2);
  std::vector<Evaluation> parts;
  for (int part = 0; part < 3; ++part) {
    parts.push_back(objective.evaluate_part(values, seed, 0, part, Cancellation::never()));
  }
  const Evaluation whole = objective.combine(parts, 0);
  double sum = 0.0;
  for (int part = 0; part < 3; ++part) {
    const double drawn =
        std::chrono::duration<double>(
            sleep_duration(settings, derive_seed(seed, static_cast<std::uint64_t>(part), 0)))
            .count();
    EXPECT_EQ(whole.metrics.at("part." + std::to_string(part) + ".sleep_s"), drawn) << part;
    sum += parts[static_cast<std::size_t>(part)].metrics.at("sleep_s");
  }
  EXPECT_EQ(whole.metrics.at("sleep_s"), sum);
  EXPECT_EQ(whole.fitness, 5.25);
}

TEST(SleepObjective, CancellationEndsTheSleepWithinOnePoll) {
  const SleepObjective objective({60000.0, 60000.0, SleepSpread::kUniform, 3});
  Cancellation cancellation;
  std::jthread canceller([&] {
    std::this_thread::sleep_for(milliseconds(30));
    cancellation.cancel();
  });
  const auto start = Clock::now();
  const Evaluation evaluation =
      objective.evaluate(std::vector<double>{0.0, 0.0, 0.0}, 1, cancellation);
  const auto elapsed = Clock::now() - start;
  EXPECT_EQ(evaluation.status, EvalStatus::cancelled);
  // A minute's sleep ends a poll after the cancellation; a loaded machine adds its delay.
  EXPECT_LT(elapsed, std::chrono::seconds(5));
}

TEST(SleepObjective, ConfigBuildsItsSpaceAndRefusesAnEmptyRange) {
  const config::Schema& schema = evocpg_schema();
  const config::Config config = config::Config::parse("objective: sleep\nsleep:\n  dimensions: 5\n",
                                                      "sleep.yaml", {}, schema);
  const Problem problem = make_problem(config);
  EXPECT_EQ(problem.space.parameters.size(), 5u);
  EXPECT_TRUE(problem.minimize);
  const config::Config empty = config::Config::parse(
      "objective: sleep\nsleep:\n  min_ms: 50\n  max_ms: 10\n", "sleep.yaml", {}, schema);
  EXPECT_THROW(make_problem(empty), config::ConfigError);
  const config::Config log_from_zero = config::Config::parse(
      "objective: sleep\nsleep:\n  min_ms: 0\n  spread: log_uniform\n", "sleep.yaml", {}, schema);
  EXPECT_THROW(make_problem(log_from_zero), config::ConfigError);
}

}  // namespace
}  // namespace evocpg

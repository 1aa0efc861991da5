// NLopt behind ask/tell: determinism, exact resume by replay, bounds and budget.
#include "optimizers/nlopt_optimizer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "baseline_test_support.hpp"
#include "objectives/dejong.hpp"
#include "optimizers/nlopt_handle.hpp"

namespace evocpg::qea {
namespace {

const testing::Objective rosenbrock = [](const Candidate& candidate) {
  return dejong_rosenbrock(candidate.values);
};

NloptSettings settings_for(const std::string& algorithm, std::uint64_t seed, int budget = 300) {
  NloptSettings settings;
  settings.algorithm = algorithm;
  settings.max_evaluations = budget;
  settings.seed = seed;
  return settings;
}

auto maker(const std::string& algorithm, std::uint64_t seed, int budget = 300) {
  return [=] {
    return std::make_unique<NloptOptimizer>(dejong_search_space(DeJongFunction::kRosenbrock),
                                            settings_for(algorithm, seed, budget));
  };
}

class EveryAlgorithm : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryAlgorithm, SameSeedGivesIdenticalHistory) {
  const testing::History first = testing::uninterrupted(maker(GetParam(), 7), rosenbrock);
  EXPECT_EQ(first, testing::uninterrupted(maker(GetParam(), 7), rosenbrock));
  EXPECT_GT(first.asked.size(), 10U);
}

TEST_P(EveryAlgorithm, ResumeReplaysToTheUninterruptedRun) {
  const testing::History expected = testing::uninterrupted(maker(GetParam(), 3), rosenbrock);
  for (const int stop_after : {0, 1, 17, 150}) {
    EXPECT_EQ(testing::resumed(maker(GetParam(), 3), rosenbrock, stop_after), expected)
        << "stopped after " << stop_after;
  }
}

TEST_P(EveryAlgorithm, RespectsBoundsAndBudget) {
  const SearchSpace space = dejong_search_space(DeJongFunction::kRosenbrock);
  NloptOptimizer optimizer(space, settings_for(GetParam(), 5, 123));
  testing::History history;
  testing::run(optimizer, rosenbrock, history);
  EXPECT_TRUE(optimizer.done());
  EXPECT_LE(history.asked.size(), 123U);
  EXPECT_EQ(optimizer.evaluations(), static_cast<int>(history.asked.size()));
  EXPECT_EQ(optimizer.generation(), optimizer.evaluations());
  for (const auto& point : history.asked) {
    for (std::size_t i = 0; i < point.size(); ++i) {
      const double x = std::bit_cast<double>(point[i]);
      EXPECT_GE(x, space.parameters[i].min);
      EXPECT_LE(x, space.parameters[i].max);
    }
  }
  EXPECT_THROW(optimizer.ask(), std::logic_error);
  EXPECT_FALSE(optimizer.termination_reason().empty());
}

TEST_P(EveryAlgorithm, BestIsTheBestPointTold) {
  NloptOptimizer optimizer(dejong_search_space(DeJongFunction::kRosenbrock),
                           settings_for(GetParam(), 2, 200));
  double lowest = std::numeric_limits<double>::infinity();
  while (!optimizer.done()) {
    const double f = rosenbrock(optimizer.ask().front());
    lowest = std::min(lowest, f);
    optimizer.tell({f});
  }
  EXPECT_EQ(optimizer.best().fitness, lowest);
  EXPECT_EQ(dejong_rosenbrock(optimizer.best().values), lowest);
}

INSTANTIATE_TEST_SUITE_P(NloptOptimizer, EveryAlgorithm,
                         ::testing::ValuesIn(supported_nlopt_algorithms()),
                         [](const auto& info) { return info.param; });

TEST(NloptOptimizer, StochasticAlgorithmsDependOnTheSeed) {
  for (const std::string algorithm : {"GN_CRS2_LM", "GN_ISRES", "GN_ESCH"}) {
    EXPECT_NE(testing::uninterrupted(maker(algorithm, 1), rosenbrock).asked,
              testing::uninterrupted(maker(algorithm, 2), rosenbrock).asked)
        << algorithm;
  }
}

TEST(NloptOptimizer, LocalAlgorithmsStartAtTheGivenPointAndConverge) {
  NloptSettings settings = settings_for("LN_BOBYQA", 1, 2000);
  settings.start = {-1.2, 1.0};
  NloptOptimizer optimizer(dejong_search_space(DeJongFunction::kRosenbrock), settings);
  EXPECT_EQ(optimizer.ask().front().values, settings.start);
  EXPECT_TRUE(optimizer.ask().front().bits.empty());
  testing::History history;
  testing::run(optimizer, rosenbrock, history);
  EXPECT_LT(optimizer.best().fitness, 1e-8);
  EXPECT_NEAR(optimizer.best().values[0], 1.0, 1e-3);
}

TEST(NloptOptimizer, MaximisingMinusFIsMinimisingF) {
  for (const std::string algorithm : {"GN_CRS2_LM", "LN_SBPLX"}) {
    NloptSettings settings = settings_for(algorithm, 4, 200);
    NloptOptimizer minimising(dejong_search_space(DeJongFunction::kRosenbrock), settings);
    settings.minimize = false;
    NloptOptimizer maximising(dejong_search_space(DeJongFunction::kRosenbrock), settings);
    testing::History minimised;
    testing::History maximised;
    testing::run(minimising, rosenbrock, minimised);
    testing::run(
        maximising, [](const Candidate& c) { return -dejong_rosenbrock(c.values); }, maximised);
    EXPECT_EQ(maximised.asked, minimised.asked) << algorithm;
    EXPECT_EQ(maximising.best().fitness, -minimising.best().fitness) << algorithm;
  }
}

TEST(NloptOptimizer, NanFitnessNeverBecomesBest) {
  NloptOptimizer optimizer(dejong_search_space(DeJongFunction::kRosenbrock),
                           settings_for("GN_CRS2_LM", 1, 50));
  int told = 0;
  while (!optimizer.done()) {
    const Candidate candidate = optimizer.ask().front();
    optimizer.tell({told++ % 2 == 0 ? std::nan("") : rosenbrock(candidate)});
  }
  EXPECT_FALSE(std::isnan(optimizer.best().fitness));
  // A checkpoint holding NaN values still resumes exactly.
  NloptOptimizer restored(dejong_search_space(DeJongFunction::kRosenbrock),
                          settings_for("GN_CRS2_LM", 1, 50));
  restored.load(nlohmann::json::parse(optimizer.save().dump()));
  EXPECT_TRUE(restored.done());
  EXPECT_EQ(restored.best().values, optimizer.best().values);
}

TEST(NloptOptimizer, RejectsAStateOfOtherSettingsOrAnotherHistory) {
  NloptOptimizer original(dejong_search_space(DeJongFunction::kRosenbrock),
                          settings_for("GN_CRS2_LM", 1));
  testing::History history;
  testing::run(original, rosenbrock, history, 80);
  const nlohmann::json state = original.save();

  NloptOptimizer other_seed(dejong_search_space(DeJongFunction::kRosenbrock),
                            settings_for("GN_CRS2_LM", 2));
  EXPECT_THROW(other_seed.load(state), std::invalid_argument);

  nlohmann::json tampered = state;
  tampered["told"][3] = 12345.0;  // NLopt then asks for other points than the saved ones
  NloptOptimizer fresh(dejong_search_space(DeJongFunction::kRosenbrock),
                       settings_for("GN_CRS2_LM", 1));
  EXPECT_THROW(fresh.load(tampered), std::runtime_error);
  EXPECT_EQ(fresh.generation(), 0);
}

TEST(NloptOptimizer, TellTakesExactlyOneFitness) {
  NloptOptimizer optimizer(dejong_search_space(DeJongFunction::kRosenbrock),
                           settings_for("LN_NELDERMEAD", 1));
  EXPECT_THROW(optimizer.tell({1.0, 2.0}), std::invalid_argument);
  NloptSettings unknown;
  unknown.algorithm = "GN_NOPE";
  EXPECT_THROW(unknown.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace evocpg::qea

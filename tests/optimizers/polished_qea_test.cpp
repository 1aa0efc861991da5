// The hybrid: QEA, then a local NLopt polish of b.
#include "optimizers/polished_qea.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "baseline_test_support.hpp"
#include "objectives/dejong.hpp"

namespace evocpg::qea {
namespace {

const testing::Objective rosenbrock = [](const Candidate& candidate) {
  return dejong_rosenbrock(candidate.values);
};

QeaSettings short_qea(std::uint64_t seed) {
  QeaSettings settings;
  settings.population = 5;
  settings.observations = 2;
  settings.max_generations = 20;  // 210 evaluations
  settings.seed = seed;
  return settings;
}

NloptSettings polish(const std::string& algorithm, int budget) {
  NloptSettings settings;
  settings.algorithm = algorithm;
  settings.max_evaluations = budget;
  settings.initial_step = 0.01;
  return settings;
}

auto maker(std::uint64_t seed, const std::string& algorithm = "LN_BOBYQA", int budget = 60) {
  return [=] {
    return std::make_unique<PolishedQea>(dejong_search_space(DeJongFunction::kRosenbrock),
                                         short_qea(seed), polish(algorithm, budget));
  };
}

TEST(PolishedQea, PolishImprovesOrKeepsTheBestOfQea) {
  for (const std::string algorithm : {"LN_BOBYQA", "LN_NELDERMEAD", "LN_SBPLX"}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      Qea alone(dejong_search_space(DeJongFunction::kRosenbrock), short_qea(seed));
      testing::History qea_history;
      testing::run(alone, rosenbrock, qea_history);

      auto hybrid = maker(seed, algorithm)();
      testing::History history;
      testing::run(*hybrid, rosenbrock, history);
      ASSERT_TRUE(hybrid->done());
      EXPECT_LE(hybrid->best().fitness, alone.best().fitness) << algorithm << " seed " << seed;
      EXPECT_EQ(rosenbrock({0, {}, hybrid->best().values}), hybrid->best().fitness);
      // The QEA phase is QEA itself, evaluation for evaluation.
      ASSERT_GE(history.asked_bits.size(), qea_history.asked_bits.size());
      EXPECT_TRUE(std::equal(qea_history.asked_bits.begin(), qea_history.asked_bits.end(),
                             history.asked_bits.begin()));
    }
  }
}

TEST(PolishedQea, BobyqaPolishGoesBelowTheGridOfQea) {
  int improved = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Qea alone(dejong_search_space(DeJongFunction::kRosenbrock), short_qea(seed));
    testing::History ignored;
    testing::run(alone, rosenbrock, ignored);
    auto hybrid = maker(seed)();
    testing::run(*hybrid, rosenbrock, ignored);
    if (hybrid->best().fitness < alone.best().fitness) ++improved;
  }
  EXPECT_EQ(improved, 5);
}

TEST(PolishedQea, SpendsQeaThenExactlyThePolishBudgetWithoutReevaluatingB) {
  auto hybrid = maker(2, "LN_BOBYQA", 40)();
  testing::History history;
  testing::run(*hybrid, rosenbrock, history);
  EXPECT_LE(history.asked.size(), 210U + 40U);
  EXPECT_EQ(hybrid->polish_evaluations(), static_cast<int>(history.asked.size()) - 210);
  EXPECT_EQ(hybrid->generation(), 21 + hybrid->polish_evaluations());
  const Solution b = [] {
    Qea alone(dejong_search_space(DeJongFunction::kRosenbrock), short_qea(2));
    testing::History ignored;
    testing::run(alone, rosenbrock, ignored);
    return alone.best();
  }();
  for (std::size_t i = 210; i < history.asked.size(); ++i) {
    std::vector<double> point;
    for (const auto bits : history.asked[i]) point.push_back(std::bit_cast<double>(bits));
    EXPECT_NE(point, b.values) << "b evaluated again at evaluation " << i;
  }
  EXPECT_NE(hybrid->termination_reason().find("polish"), std::string::npos);
}

TEST(PolishedQea, ResumeIsBitIdenticalInEitherPhase) {
  const testing::History expected = testing::uninterrupted(maker(3), rosenbrock);
  for (const int stop_after : {0, 5, 21, 22, 40}) {
    EXPECT_EQ(testing::resumed(maker(3), rosenbrock, stop_after), expected)
        << "stopped after " << stop_after;
  }
}

}  // namespace
}  // namespace evocpg::qea

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "qea/qbit.hpp"
#include "qea/qea.hpp"
#include "qea_test_support.hpp"

namespace evocpg::qea {
namespace {

using ::testing::StartsWith;

QeaSettings onemax_settings() {
  QeaSettings settings;
  settings.population = 3;
  settings.observations = 2;
  settings.minimize = false;
  settings.max_generations = 5000;
  return settings;
}

TEST(QeaTermination, MaxGenerationsCountsGenerationsAfterTheInitialOne) {
  for (const int max_generations : {0, 1, 7}) {
    QeaSettings settings = onemax_settings();
    settings.max_generations = max_generations;
    Qea qea(testing::bit_space(1, 8), settings);
    int tells = 0;
    while (!qea.done()) {
      testing::run_generation(qea, testing::count_ones);
      ++tells;
    }
    EXPECT_EQ(tells, max_generations + 1);
    EXPECT_THAT(qea.termination_reason(), StartsWith("max_generations"));
    EXPECT_THROW(qea.ask(), std::logic_error);
    EXPECT_THROW(qea.tell({}), std::logic_error);
  }
}

double probability_of_observing_best(const Qea& qea) {
  const std::vector<std::uint8_t> best = qea.best().bits;
  double total = 0.0;
  for (int i = 0; i < qea.settings().population; ++i) {
    double product = 1.0;
    const auto angles = qea.q_angles(i);
    for (std::size_t k = 0; k < best.size(); ++k) product *= probability_of(best[k], angles[k]);
    total += product;
  }
  return total / qea.settings().population;
}

TEST(QeaTermination, GammaFiresWhenQHasConvergedToBestAndNotBefore) {
  QeaSettings settings = onemax_settings();
  settings.gamma = 0.9;
  Qea qea(testing::bit_space(1, 8), settings);
  EXPECT_EQ(qea.best_observation_probability(), 0.0);
  int generations = 0;
  while (!qea.done()) {
    testing::run_generation(qea, testing::count_ones);
    ++generations;
    EXPECT_DOUBLE_EQ(qea.best_observation_probability(), probability_of_observing_best(qea));
    if (!qea.done()) {
      EXPECT_LT(qea.best_observation_probability(), settings.gamma);
    }
  }
  EXPECT_THAT(qea.termination_reason(), StartsWith("gamma"));
  EXPECT_GE(qea.best_observation_probability(), settings.gamma);
  EXPECT_LT(generations, settings.max_generations);
  EXPECT_GT(generations, 10);  // Q starts at 2^-8 for any string; it takes many rotations
  EXPECT_EQ(qea.best().fitness, 8.0);
  for (int i = 0; i < settings.population; ++i) {
    for (double angle : qea.q_angles(i)) EXPECT_GT(probability_of_one(angle), 0.9);
  }
}

TEST(QeaTermination, GammaOffRunsToMaxGenerations) {
  QeaSettings settings = onemax_settings();
  settings.max_generations = 300;
  Qea qea(testing::bit_space(1, 8), settings);
  while (!qea.done()) testing::run_generation(qea, testing::count_ones);
  EXPECT_GE(qea.best_observation_probability(), 0.9);  // converged, yet gamma = 0 is off
  EXPECT_THAT(qea.termination_reason(), StartsWith("max_generations"));
}

}  // namespace
}  // namespace evocpg::qea

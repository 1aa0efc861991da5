// The H-epsilon gate (Han & Kim 2004) as run inside Qea.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "qea/qbit.hpp"
#include "qea/qea.hpp"
#include "qea_test_support.hpp"

namespace evocpg::qea {
namespace {

struct ProbabilityRange {
  double lowest = 0.5;
  double highest = 0.5;
};

// On onemax every Q-bit is driven towards |1> for as long as some observation is worse than
// B_i; plain rotation takes probabilities beyond 1 - eps, the H-epsilon gate must stop them.
ProbabilityRange probabilities_seen_during_run(double h_epsilon) {
  QeaSettings settings;
  settings.population = 3;
  settings.observations = 2;
  settings.minimize = false;
  settings.max_generations = 400;
  settings.h_epsilon = h_epsilon;
  settings.rotation_table = {0.0, 0.0, 0.03, 0.0, -0.03, 0.0, 0.0, 0.0};
  Qea qea(testing::bit_space(2, 8), settings);
  ProbabilityRange range;
  while (!qea.done()) {
    testing::run_generation(qea, testing::count_ones);
    for (int i = 0; i < settings.population; ++i) {
      for (double angle : qea.q_angles(i)) {
        range.lowest = std::min(range.lowest, probability_of_one(angle));
        range.highest = std::max(range.highest, probability_of_one(angle));
      }
    }
  }
  return range;
}

TEST(QeaHEpsilon, KeepsProbabilitiesInsideEpsilonBand) {
  constexpr double kEpsilon = 0.05;
  constexpr double kRoundOff = 1e-12;
  const ProbabilityRange free = probabilities_seen_during_run(0.0);
  EXPECT_TRUE(free.lowest < kEpsilon || free.highest > 1.0 - kEpsilon);

  const ProbabilityRange gated = probabilities_seen_during_run(kEpsilon);
  EXPECT_GE(gated.lowest, kEpsilon - kRoundOff);
  EXPECT_LE(gated.highest, 1.0 - kEpsilon + kRoundOff);
  EXPECT_NEAR(gated.highest, 1.0 - kEpsilon, kRoundOff);  // the gate, not chance, held it
}

}  // namespace
}  // namespace evocpg::qea

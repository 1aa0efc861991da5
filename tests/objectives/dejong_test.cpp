#include "objectives/dejong.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "qea/qea.hpp"
#include "tests/qea/qea_test_support.hpp"

namespace evocpg::qea {
namespace {

TEST(DeJong, KnownValues) {
  const std::vector<double> three{1.0, -2.0, 0.5};
  EXPECT_DOUBLE_EQ(dejong_sphere(three), 5.25);
  EXPECT_DOUBLE_EQ(dejong_rosenbrock(std::vector<double>{1.0, 1.0}), 0.0);
  EXPECT_DOUBLE_EQ(dejong_rosenbrock(std::vector<double>{0.0, 0.0}), 1.0);
  EXPECT_DOUBLE_EQ(dejong_rosenbrock(std::vector<double>{-1.0, 2.0}), 104.0);
  EXPECT_THROW(dejong_rosenbrock(three), std::invalid_argument);
  // 30 + floor(-5.1) * 5 = 0, the minimum; floor(-0.5) = -1, floor(4.9) = 4.
  EXPECT_EQ(dejong_step(std::vector<double>(5, -5.1)), 0.0);
  EXPECT_EQ(dejong_step(std::vector<double>{-0.5, 4.9, 0.0, 0.0, 0.0}), 33.0);
  EXPECT_DOUBLE_EQ(dejong_quartic(std::vector<double>{1.0, 1.0, 0.5}, false, 0),
                   1.0 + 2.0 + 3.0 / 16.0);
}

TEST(DeJong, QuarticNoiseIsSeededStandardNormal) {
  const std::vector<double> zero(30, 0.0);
  EXPECT_EQ(dejong_quartic(zero, true, 42), dejong_quartic(zero, true, 42));
  EXPECT_NE(dejong_quartic(zero, true, 42), dejong_quartic(zero, true, 43));
  double sum = 0.0;
  double sum_squares = 0.0;
  constexpr int kDraws = 20000;
  for (int seed = 0; seed < kDraws; ++seed) {
    const double draw = dejong_quartic(zero, true, static_cast<std::uint64_t>(seed));
    sum += draw;
    sum_squares += draw * draw;
  }
  EXPECT_NEAR(sum / kDraws, 0.0, 0.03);
  EXPECT_NEAR(sum_squares / kDraws, 1.0, 0.04);
}

TEST(DeJong, SearchSpacesFollowHansHarness) {
  const SearchSpace f1 = dejong_search_space(DeJongFunction::kSphere);
  ASSERT_EQ(f1.parameters.size(), 3u);
  EXPECT_EQ(f1.parameters[0].bits, 18);
  EXPECT_EQ(f1.parameters[2].min, -5.12);
  const SearchSpace f2 = dejong_search_space(DeJongFunction::kRosenbrock);
  ASSERT_EQ(f2.parameters.size(), 2u);
  EXPECT_EQ(f2.parameters[1].bits, 25);
  EXPECT_EQ(f2.parameters[1].max, 2.048);
  EXPECT_EQ(dejong_search_space(DeJongFunction::kStep).total_bits(), 5 * 18);
  EXPECT_EQ(dejong_search_space(DeJongFunction::kQuartic).parameters.size(), 30u);
}

std::uint64_t integer_of(const std::vector<std::uint8_t>& bits, int first, int count) {
  std::uint64_t integer = 0;
  for (int k = first; k < first + count; ++k) integer = (integer << 1) | bits[k];
  return integer;
}

// 2^18 - 1 intervals over a symmetric range: 0 falls exactly between the grid points 131071
// and 131072 (x = -/+ 10.24 / 262143 / 2), every other point is at least three times farther.
// So the best grid points of F1 are the 8 combinations of those two per variable.
TEST(DeJong, QeaWithHansSettingsReachesBestGridPointOfSphere) {
  const SearchSpace space = dejong_search_space(DeJongFunction::kSphere);
  constexpr std::uint64_t kBelowZero = 131071;
  constexpr std::uint64_t kAboveZero = 131072;
  double worst_of_best_points = 0.0;
  for (int combination = 0; combination < 8; ++combination) {
    std::vector<double> x;
    for (int v = 0; v < 3; ++v) {
      const std::uint64_t integer = (combination >> v) & 1 ? kAboveZero : kBelowZero;
      x.push_back(-5.12 + static_cast<double>(integer) * 10.24 / 262143.0);
    }
    worst_of_best_points = std::max(worst_of_best_points, dejong_sphere(x));
  }

  // Budget: 500 generations (half of Han's 1000); seeds 1-10 reached it by generation 309.
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    QeaSettings settings;
    settings.population = 15;
    settings.observations = 2;
    settings.max_generations = 500;
    settings.seed = seed;
    Qea qea(space, settings);
    while (!qea.done()) {
      testing::run_generation(
          qea, [](const Candidate& candidate) { return dejong_sphere(candidate.values); });
    }
    const Solution best = qea.best();
    for (int v = 0; v < 3; ++v) {
      const std::uint64_t integer = integer_of(best.bits, v * 18, 18);
      EXPECT_TRUE(integer == kBelowZero || integer == kAboveZero)
          << "seed " << seed << " variable " << v << " at grid point " << integer;
    }
    EXPECT_LE(best.fitness, worst_of_best_points) << "seed " << seed;
  }
}

}  // namespace
}  // namespace evocpg::qea

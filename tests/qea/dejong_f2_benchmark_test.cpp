// De Jong F2 with the settings of Han's 2002 harness over 30 seeds: a regression guard on the
// quality of the whole algorithm, not only on its individual steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <vector>

#include "objectives/dejong.hpp"
#include "qea/qea.hpp"
#include "qea_test_support.hpp"

namespace evocpg::qea {
namespace {

TEST(DeJongF2Benchmark, ThirtySeedsWithHansSettings) {
  constexpr int kSeeds = 30;
  std::vector<double> best_fitness;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    QeaSettings settings;
    settings.population = 15;
    settings.observations = 2;
    settings.local_period = 1;
    settings.local_group_size = 3;
    settings.global_period = 100;
    settings.max_generations = 1000;
    settings.minimize = true;
    settings.seed = seed;
    Qea qea(dejong_search_space(DeJongFunction::kRosenbrock), settings);
    while (!qea.done()) {
      testing::run_generation(
          qea, [](const Candidate& candidate) { return dejong_rosenbrock(candidate.values); });
    }
    best_fitness.push_back(qea.best().fitness);
  }
  std::sort(best_fitness.begin(), best_fitness.end());
  const double median = 0.5 * (best_fitness[kSeeds / 2 - 1] + best_fitness[kSeeds / 2]);
  const double mean = std::accumulate(best_fitness.begin(), best_fitness.end(), 0.0) / kSeeds;
  std::printf("De Jong F2, %d seeds: median %.6g mean %.6g best %.6g worst %.6g\n", kSeeds, median,
              mean, best_fitness.front(), best_fitness.back());
  // Measured (seeds 1-30): median 1.20e-4, mean 1.47e-3, worst 2.56e-2. The bounds leave
  // about an order of magnitude; F2 at the start is around 1e2 to 1e3.
  EXPECT_LT(median, 1e-3);
  EXPECT_LT(mean, 1e-2);
  EXPECT_LT(best_fitness.back(), 0.1);
}

}  // namespace
}  // namespace evocpg::qea

// Random search: the floor of the comparison. Deterministic, resumable, within budget.
#include "optimizers/random_search.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "baseline_test_support.hpp"
#include "objectives/dejong.hpp"
#include "objectives/knapsack.hpp"

namespace evocpg::qea {
namespace {

const testing::Objective sphere = [](const Candidate& candidate) {
  return dejong_sphere(candidate.values);
};

auto maker(std::uint64_t seed, int budget = 95, int batch = 10) {
  return [=] {
    RandomSearchSettings settings;
    settings.max_evaluations = budget;
    settings.batch = batch;
    settings.seed = seed;
    return std::make_unique<RandomSearch>(dejong_search_space(DeJongFunction::kSphere), settings);
  };
}

TEST(RandomSearch, SameSeedGivesIdenticalHistoryOtherSeedsDiffer) {
  EXPECT_EQ(testing::uninterrupted(maker(4), sphere), testing::uninterrupted(maker(4), sphere));
  EXPECT_NE(testing::uninterrupted(maker(4), sphere).asked,
            testing::uninterrupted(maker(5), sphere).asked);
}

TEST(RandomSearch, ResumeIsBitIdentical) {
  for (const int stop_after : {0, 1, 5, 9}) {
    EXPECT_EQ(testing::resumed(maker(6), sphere, stop_after),
              testing::uninterrupted(maker(6), sphere))
        << "stopped after " << stop_after;
  }
}

TEST(RandomSearch, SpendsExactlyTheBudgetInBatches) {
  auto optimizer = maker(1, 95, 10)();
  std::vector<std::size_t> sizes;
  while (!optimizer->done()) {
    sizes.push_back(optimizer->ask().size());
    optimizer->tell(std::vector<double>(optimizer->ask().size(), 1.0));
  }
  EXPECT_EQ(sizes, (std::vector<std::size_t>{10, 10, 10, 10, 10, 10, 10, 10, 10, 5}));
  EXPECT_THROW(optimizer->ask(), std::logic_error);
}

TEST(RandomSearch, BestIsTheBestCandidateAndDecodesItsBits) {
  auto optimizer = maker(2)();
  const SearchSpace space = dejong_search_space(DeJongFunction::kSphere);
  double lowest = HUGE_VAL;
  while (!optimizer->done()) {
    std::vector<double> fitness;
    for (const Candidate& candidate : optimizer->ask()) {
      EXPECT_EQ(space.decode(candidate.bits), candidate.values);
      fitness.push_back(sphere(candidate));
      lowest = std::min(lowest, fitness.back());
    }
    optimizer->tell(fitness);
  }
  EXPECT_EQ(optimizer->best().fitness, lowest);
  EXPECT_EQ(dejong_sphere(optimizer->best().values), lowest);
}

TEST(RandomSearch, RepairsEveryKnapsackCandidate) {
  const KnapsackInstance instance = generate_knapsack(100, 1);
  RandomSearchSettings settings;
  settings.max_evaluations = 200;
  settings.minimize = false;
  RandomSearch search(knapsack_search_space(instance), settings, knapsack_repair(instance));
  while (!search.done()) {
    std::vector<double> fitness;
    for (const Candidate& candidate : search.ask()) {
      EXPECT_TRUE(is_feasible(instance, candidate.bits));
      fitness.push_back(total_profit(instance, candidate.bits));
    }
    search.tell(fitness);
  }
  EXPECT_GT(search.best().fitness, 0.0);
}

}  // namespace
}  // namespace evocpg::qea

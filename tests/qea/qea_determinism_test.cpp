// Seeded determinism and bit-exact checkpoint/resume of Qea.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/eval/seeding.hpp"
#include "objectives/dejong.hpp"
#include "objectives/knapsack.hpp"
#include "qea/qea.hpp"
#include "qea_test_support.hpp"

namespace evocpg::qea {
namespace {

struct Problem {
  SearchSpace space;
  QeaSettings settings;
  Repair repair;
  testing::Objective objective;
};

// F4 with noise draws from derive_seed, so the history also depends on seeded evaluations.
Problem noisy_quartic(std::uint64_t seed) {
  QeaSettings settings;
  settings.population = 5;
  settings.observations = 2;
  settings.max_generations = 40;
  settings.global_period = 7;
  settings.h_epsilon = 0.01;
  settings.seed = seed;
  return {dejong_search_space(DeJongFunction::kQuartic),
          settings,
          {},
          [seed](const Candidate& candidate) {
            return dejong(DeJongFunction::kQuartic, candidate.values, true,
                          derive_seed(seed, 0, candidate.index));
          }};
}

Problem knapsack(std::uint64_t seed) {
  const KnapsackInstance instance = generate_knapsack(60, 11);
  QeaSettings settings;
  settings.minimize = false;
  settings.max_generations = 40;
  settings.seed = seed;
  return {
      knapsack_search_space(instance), settings, knapsack_repair(instance),
      [instance](const Candidate& candidate) { return total_profit(instance, candidate.bits); }};
}

// Every batch's bits, then the final best, as one comparable record.
struct History {
  std::vector<std::vector<std::uint8_t>> asked;
  std::vector<std::uint8_t> best_bits;
  std::uint64_t best_fitness_bits = 0;
  bool operator==(const History&) const = default;
};

void run_to_end(Qea& qea, const Problem& problem, History& history) {
  while (!qea.done()) {
    for (const Candidate& candidate : testing::run_generation(qea, problem.objective)) {
      history.asked.push_back(candidate.bits);
    }
  }
  history.best_bits = qea.best().bits;
  history.best_fitness_bits = std::bit_cast<std::uint64_t>(qea.best().fitness);
}

History uninterrupted(const Problem& problem) {
  Qea qea(problem.space, problem.settings, problem.repair);
  History history;
  run_to_end(qea, problem, history);
  return history;
}

// Runs `stop_after` generations, checkpoints through JSON text, resumes in a fresh Qea.
History resumed(const Problem& problem, int stop_after) {
  History history;
  std::string checkpoint;
  {
    Qea first(problem.space, problem.settings, problem.repair);
    for (int g = 0; g < stop_after; ++g) {
      for (const Candidate& candidate : testing::run_generation(first, problem.objective)) {
        history.asked.push_back(candidate.bits);
      }
    }
    checkpoint = first.save().dump();
  }
  Qea second(problem.space, problem.settings, problem.repair);
  second.load(nlohmann::json::parse(checkpoint));
  EXPECT_EQ(second.generation(), stop_after);
  run_to_end(second, problem, history);
  return history;
}

TEST(QeaDeterminism, SameSeedGivesIdenticalHistory) {
  EXPECT_EQ(uninterrupted(noisy_quartic(3)), uninterrupted(noisy_quartic(3)));
  EXPECT_EQ(uninterrupted(knapsack(3)), uninterrupted(knapsack(3)));
}

TEST(QeaDeterminism, DifferentSeedsGiveDifferentHistories) {
  EXPECT_NE(uninterrupted(noisy_quartic(3)).asked, uninterrupted(noisy_quartic(4)).asked);
  EXPECT_NE(uninterrupted(knapsack(3)).asked, uninterrupted(knapsack(4)).asked);
}

TEST(QeaDeterminism, AskIsStableUntilTell) {
  Qea qea(testing::bit_space(2, 8), QeaSettings{});
  const std::vector<Candidate> first = qea.ask();
  const std::vector<Candidate>& second = qea.ask();
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].bits, second[i].bits);
    EXPECT_EQ(first[i].index, i);
  }
}

TEST(QeaCheckpoint, ResumeIsBitIdenticalToUninterruptedRun) {
  for (const int stop_after : {0, 1, 7, 23, 41}) {
    EXPECT_EQ(resumed(noisy_quartic(5), stop_after), uninterrupted(noisy_quartic(5)))
        << "stopped after " << stop_after;
    EXPECT_EQ(resumed(knapsack(5), stop_after), uninterrupted(knapsack(5)))
        << "stopped after " << stop_after;
  }
}

TEST(QeaCheckpoint, AnglesAndFitnessesRoundTripExactly) {
  const Problem problem = noisy_quartic(9);
  Qea original(problem.space, problem.settings, problem.repair);
  for (int g = 0; g < 12; ++g) testing::run_generation(original, problem.objective);
  Qea restored(problem.space, problem.settings, problem.repair);
  restored.load(nlohmann::json::parse(original.save().dump()));
  for (int i = 0; i < problem.settings.population; ++i) {
    const auto a = original.q_angles(i);
    const auto b = restored.q_angles(i);
    for (std::size_t k = 0; k < a.size(); ++k) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(a[k]), std::bit_cast<std::uint64_t>(b[k]));
    }
    EXPECT_EQ(std::bit_cast<std::uint64_t>(original.stored_bests()[i].fitness),
              std::bit_cast<std::uint64_t>(restored.stored_bests()[i].fitness));
  }
  EXPECT_EQ(original.save(), restored.save());
}

TEST(QeaCheckpoint, InfiniteFitnessFromNanSurvives) {
  QeaSettings settings;
  settings.population = 2;
  settings.observations = 1;
  Qea original(testing::bit_space(1, 8), settings);
  original.tell({std::nan(""), std::nan("")});
  Qea restored(testing::bit_space(1, 8), settings);
  restored.load(nlohmann::json::parse(original.save().dump()));
  EXPECT_EQ(restored.best().fitness, INFINITY);
  EXPECT_EQ(restored.save(), original.save());
}

TEST(QeaCheckpoint, DoneStateRoundTrips) {
  QeaSettings settings;
  settings.max_generations = 2;
  Qea original(testing::bit_space(1, 8), settings);
  while (!original.done()) testing::run_generation(original, testing::count_ones);
  Qea restored(testing::bit_space(1, 8), settings);
  restored.load(nlohmann::json::parse(original.save().dump()));
  EXPECT_TRUE(restored.done());
  EXPECT_EQ(restored.termination_reason(), original.termination_reason());
  EXPECT_EQ(restored.best().bits, original.best().bits);
}

// A search ended by its budget goes on, given a larger one, as if given it from the start.
TEST(QeaCheckpoint, AFinishedSearchGoesOnUnderALargerBudget) {
  for (const Problem& problem : {noisy_quartic(6), knapsack(6)}) {
    Problem smaller = problem;
    smaller.settings.max_generations = 15;
    History history;
    Qea first(smaller.space, smaller.settings, smaller.repair);
    run_to_end(first, smaller, history);
    ASSERT_EQ(first.termination_reason().rfind("max_generations:", 0), 0u);
    Qea extended(problem.space, problem.settings, problem.repair);
    extended.load(nlohmann::json::parse(first.save().dump()));
    EXPECT_FALSE(extended.done());
    EXPECT_EQ(extended.generation(), 16);
    run_to_end(extended, problem, history);
    EXPECT_EQ(history, uninterrupted(problem));
    EXPECT_EQ(extended.save(), [&] {
      Qea whole(problem.space, problem.settings, problem.repair);
      History ignored;
      run_to_end(whole, problem, ignored);
      return whole.save();
    }());

    // A budget only grows: a state of a larger one is another search's.
    Qea shorter(smaller.space, smaller.settings, smaller.repair);
    EXPECT_THROW(shorter.load(extended.save()), std::invalid_argument);
  }
}

TEST(QeaCheckpoint, RejectsStateOfDifferentSettingsOrSpace) {
  QeaSettings settings;
  Qea original(testing::bit_space(1, 8), settings);
  const nlohmann::json state = original.save();

  QeaSettings other_seed = settings;
  other_seed.seed = 2;
  Qea wrong_seed(testing::bit_space(1, 8), other_seed);
  EXPECT_THROW(wrong_seed.load(state), std::invalid_argument);

  Qea wrong_space(testing::bit_space(1, 9), settings);
  EXPECT_THROW(wrong_space.load(state), std::invalid_argument);

  nlohmann::json damaged = state;
  damaged["rng"] = "not a generator state";
  Qea target(testing::bit_space(1, 8), settings);
  const nlohmann::json before = target.save();
  EXPECT_THROW(target.load(damaged), std::invalid_argument);
  EXPECT_EQ(target.save(), before);
}

}  // namespace
}  // namespace evocpg::qea

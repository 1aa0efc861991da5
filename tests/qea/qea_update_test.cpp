// The Q-bit update of Han & Kim 2002 as run inside Qea: which table entry acts on which bit,
// when nothing happens, and what each individual is rotated towards.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "qea/qbit.hpp"
#include "qea/qea.hpp"
#include "qea_test_support.hpp"

namespace evocpg::qea {
namespace {

constexpr double kPi = std::numbers::pi;

QeaSettings single_individual(std::array<double, 8> table, bool minimize) {
  QeaSettings settings;
  settings.population = 1;
  settings.observations = 1;
  settings.rotation_table = table;
  settings.minimize = minimize;
  settings.max_generations = 10;
  return settings;
}

struct TwoGenerations {
  std::vector<std::uint8_t> stored_best;  // B after generation 0
  std::vector<std::uint8_t> observed;     // observation of generation 1
  std::vector<double> angles;             // Q after generation 1
};

// Generation 0 establishes B from its single observation; generation 1's observation gets
// `second_fitness`.
TwoGenerations run_two_generations(const QeaSettings& settings, double first_fitness,
                                   double second_fitness) {
  Qea qea(testing::bit_space(4, 16), settings);
  TwoGenerations result;
  result.stored_best = qea.ask()[0].bits;
  qea.tell({first_fitness});
  result.observed = qea.ask()[0].bits;
  qea.tell({second_fitness});
  const auto angles = qea.q_angles(0);
  result.angles.assign(angles.begin(), angles.end());
  return result;
}

// Without this the per-entry checks below could pass vacuously.
void expect_all_bit_pairs_present(const TwoGenerations& run) {
  std::set<std::pair<int, int>> pairs;
  for (std::size_t k = 0; k < run.observed.size(); ++k) {
    pairs.insert({run.observed[k], run.stored_best[k]});
  }
  ASSERT_EQ(pairs.size(), 4u);
}

class RotationTableEntry : public ::testing::TestWithParam<std::tuple<int, bool>> {};

// Only bits whose (x, b, c = 0) index names the single non-zero entry move, by exactly that
// angle; entries with c = 1 never act because an observation at least as good as B_i skips
// the update.
TEST_P(RotationTableEntry, RotatesExactlyTheBitsItNames) {
  const auto [entry, minimize] = GetParam();
  std::array<double, 8> table{};
  table[entry] = entry % 4 == 0 ? -0.05 : 0.05;
  const double worse = minimize ? 1.0 : -1.0;
  const TwoGenerations run = run_two_generations(single_individual(table, minimize), 0.0, worse);
  expect_all_bit_pairs_present(run);
  for (std::size_t k = 0; k < run.angles.size(); ++k) {
    const int index = run.observed[k] * 4 + run.stored_best[k] * 2;
    const double expected = kInitialQbitAngle + (index == entry ? table[entry] * kPi : 0.0);
    EXPECT_EQ(run.angles[k], expected) << "bit " << k << " index " << index;
  }
}

INSTANTIATE_TEST_SUITE_P(AllEntriesBothSenses, RotationTableEntry,
                         ::testing::Combine(::testing::Range(0, 8), ::testing::Bool()),
                         [](const ::testing::TestParamInfo<std::tuple<int, bool>>& info) {
                           return "entry" + std::to_string(std::get<0>(info.param)) +
                                  (std::get<1>(info.param) ? "_minimize" : "_maximize");
                         });

TEST(QeaUpdate, HanTableMovesDisagreeingBitsTowardsStoredBest) {
  for (const bool minimize : {true, false}) {
    const TwoGenerations run = run_two_generations(
        single_individual(QeaSettings{}.rotation_table, minimize), 0.0, minimize ? 2.0 : -2.0);
    expect_all_bit_pairs_present(run);
    for (std::size_t k = 0; k < run.angles.size(); ++k) {
      const double before = probability_of_one(kInitialQbitAngle);
      const double after = probability_of_one(run.angles[k]);
      if (run.observed[k] == run.stored_best[k]) {
        EXPECT_EQ(run.angles[k], kInitialQbitAngle);
      } else if (run.stored_best[k] == 1) {
        EXPECT_GT(after, before);
      } else {
        EXPECT_LT(after, before);
      }
    }
  }
}

TEST(QeaUpdate, NoRotationWhenObservationIsAtLeastAsGood) {
  std::array<double, 8> every_entry;
  every_entry.fill(0.05);
  for (const bool minimize : {true, false}) {
    const QeaSettings settings = single_individual(every_entry, minimize);
    for (const double second : {0.0, minimize ? -1.0 : 1.0}) {  // equal, then better
      const TwoGenerations run = run_two_generations(settings, 0.0, second);
      for (double angle : run.angles) EXPECT_EQ(angle, kInitialQbitAngle);
    }
  }
}

TEST(QeaUpdate, RotatesTowardsOwnStoredBestNotGlobalBest) {
  QeaSettings settings;
  settings.population = 2;
  settings.observations = 1;
  settings.local_group_size = 1;  // local migration leaves every B_i alone
  settings.global_period = 1000;
  Qea qea(testing::bit_space(4, 16), settings);
  const auto first = qea.ask();
  qea.tell({5.0, 0.0});  // individual 1 holds b
  ASSERT_EQ(qea.best().bits, first[1].bits);
  const std::vector<std::uint8_t> own_best = first[0].bits;
  const std::vector<std::uint8_t> observed = qea.ask()[0].bits;
  qea.tell({6.0, 1.0});

  const auto angles = qea.q_angles(0);
  int bits_where_targets_differ = 0;
  for (std::size_t k = 0; k < angles.size(); ++k) {
    double expected = kInitialQbitAngle;
    if (observed[k] == 0 && own_best[k] == 1) expected += 0.01 * kPi;
    if (observed[k] == 1 && own_best[k] == 0) expected -= 0.01 * kPi;
    EXPECT_EQ(angles[k], expected) << k;
    if (observed[k] != own_best[k] && own_best[k] != first[1].bits[k]) {
      ++bits_where_targets_differ;
    }
  }
  EXPECT_GT(bits_where_targets_differ, 0);
}

TEST(QeaUpdate, EveryWorseObservationRotatesOnce) {
  QeaSettings settings = single_individual(QeaSettings{}.rotation_table, true);
  settings.observations = 2;
  Qea qea(testing::bit_space(4, 16), settings);
  qea.tell({0.0, 3.0});
  const std::vector<std::uint8_t> stored = qea.stored_bests()[0].bits;
  const std::vector<Candidate> batch = qea.ask();
  qea.tell({1.0, 2.0});
  const auto angles = qea.q_angles(0);
  for (std::size_t k = 0; k < angles.size(); ++k) {
    double expected = kInitialQbitAngle;
    for (const Candidate& observation : batch) {
      if (observation.bits[k] == 0 && stored[k] == 1) expected += 0.01 * kPi;
      if (observation.bits[k] == 1 && stored[k] == 0) expected -= 0.01 * kPi;
    }
    EXPECT_NEAR(angles[k], expected, 1e-15) << k;
  }
}

TEST(QeaUpdate, NanFitnessCountsAsWorst) {
  for (const bool minimize : {true, false}) {
    QeaSettings settings = single_individual(QeaSettings{}.rotation_table, minimize);
    settings.observations = 2;
    Qea qea(testing::bit_space(2, 8), settings);
    const auto first = qea.ask();
    qea.tell({std::nan(""), 7.0});
    EXPECT_EQ(qea.best().bits, first[1].bits);
    EXPECT_EQ(qea.best().fitness, 7.0);
    qea.tell({std::nan(""), std::nan("")});
    EXPECT_EQ(qea.best().fitness, 7.0);
    for (double angle : qea.q_angles(0)) EXPECT_TRUE(std::isfinite(angle));
  }
}

TEST(QeaUpdate, StoredBestIsReplacedOnTies) {
  QeaSettings settings = single_individual(QeaSettings{}.rotation_table, true);
  Qea qea(testing::bit_space(2, 8), settings);
  qea.tell({1.0});
  const auto tied = qea.ask()[0].bits;
  qea.tell({1.0});
  EXPECT_EQ(qea.stored_bests()[0].bits, tied);
}

TEST(QeaUpdate, TellRejectsWrongCount) {
  Qea qea(testing::bit_space(2, 8), single_individual(QeaSettings{}.rotation_table, true));
  EXPECT_THROW(qea.tell({1.0, 2.0}), std::invalid_argument);
}

}  // namespace
}  // namespace evocpg::qea

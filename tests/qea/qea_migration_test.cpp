// Migration of Han & Kim 2002: attractors B_i move between individuals, Q-bits never do.
#include <gtest/gtest.h>

#include <vector>

#include "qea/qbit.hpp"
#include "qea/qea.hpp"
#include "qea_test_support.hpp"

namespace evocpg::qea {
namespace {

// A zero rotation table leaves migration as the only thing that could alter Q.
QeaSettings six_in_two_groups(int local_period, int global_period) {
  QeaSettings settings;
  settings.population = 6;
  settings.observations = 1;
  settings.local_group_size = 3;
  settings.local_period = local_period;
  settings.global_period = global_period;
  settings.rotation_table.fill(0.0);
  settings.max_generations = 20;
  return settings;
}

std::vector<std::vector<std::uint8_t>> stored_bits(const Qea& qea) {
  std::vector<std::vector<std::uint8_t>> bits;
  for (const Solution& stored : qea.stored_bests()) bits.push_back(stored.bits);
  return bits;
}

void expect_q_untouched(const Qea& qea) {
  for (int i = 0; i < qea.settings().population; ++i) {
    for (double angle : qea.q_angles(i)) EXPECT_EQ(angle, kInitialQbitAngle);
  }
}

const std::vector<double> kAllWorse(6, 100.0);

TEST(QeaMigration, NoneAtGenerationZero) {
  Qea qea(testing::bit_space(2, 12), six_in_two_groups(1, 1));
  const auto initial = qea.ask();
  qea.tell({5, 3, 4, 9, 7, 8});
  for (int i = 0; i < 6; ++i) EXPECT_EQ(qea.stored_bests()[i].bits, initial[i].bits) << i;
}

TEST(QeaMigration, LocalCopiesEachGroupsBestOverItsGroup) {
  Qea qea(testing::bit_space(2, 12), six_in_two_groups(1, 100));
  const auto initial = qea.ask();
  qea.tell({5, 3, 4, 9, 7, 8});
  qea.tell(kAllWorse);  // t = 1: local migration, B unchanged by the observations
  const auto stored = qea.stored_bests();
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(stored[i].bits, initial[1].bits) << i;
    EXPECT_EQ(stored[i].fitness, 3.0);
  }
  for (int i = 3; i < 6; ++i) {
    EXPECT_EQ(stored[i].bits, initial[4].bits) << i;
    EXPECT_EQ(stored[i].fitness, 7.0);
  }
  expect_q_untouched(qea);
}

TEST(QeaMigration, LocalTiesGoToTheLaterIndividual) {
  Qea qea(testing::bit_space(2, 12), six_in_two_groups(1, 100));
  const auto initial = qea.ask();
  qea.tell({3, 3, 4, 9, 7, 7});
  qea.tell(kAllWorse);
  EXPECT_EQ(qea.stored_bests()[0].bits, initial[1].bits);
  EXPECT_EQ(qea.stored_bests()[3].bits, initial[5].bits);
}

TEST(QeaMigration, LastGroupMayBeSmaller) {
  QeaSettings settings = six_in_two_groups(1, 100);
  settings.local_group_size = 4;  // groups {0..3}, {4, 5}
  Qea qea(testing::bit_space(2, 12), settings);
  const auto initial = qea.ask();
  qea.tell({5, 3, 4, 9, 8, 7});
  qea.tell(kAllWorse);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(qea.stored_bests()[i].bits, initial[1].bits) << i;
  for (int i = 4; i < 6; ++i) EXPECT_EQ(qea.stored_bests()[i].bits, initial[5].bits) << i;
}

TEST(QeaMigration, LocalOnlyAtItsPeriod) {
  Qea qea(testing::bit_space(2, 12), six_in_two_groups(2, 100));
  const auto initial = qea.ask();
  qea.tell({5, 3, 4, 9, 7, 8});
  qea.tell(kAllWorse);  // t = 1: 1 % 2 != 0
  for (int i = 0; i < 6; ++i) EXPECT_EQ(qea.stored_bests()[i].bits, initial[i].bits) << i;
  qea.tell(kAllWorse);  // t = 2
  EXPECT_EQ(qea.stored_bests()[0].bits, initial[1].bits);
}

TEST(QeaMigration, GlobalAtItsPeriodCopiesBestToAll) {
  Qea qea(testing::bit_space(2, 12), six_in_two_groups(1, 3));
  const auto initial = qea.ask();
  qea.tell({5, 3, 4, 9, 7, 8});
  qea.tell(kAllWorse);  // t = 1 local
  qea.tell(kAllWorse);  // t = 2 local
  ASSERT_NE(qea.stored_bests()[3].bits, initial[1].bits);
  qea.tell(kAllWorse);  // t = 3 global
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(qea.stored_bests()[i].bits, initial[1].bits) << i;
    EXPECT_EQ(qea.stored_bests()[i].fitness, 3.0);
  }
  EXPECT_EQ(qea.best().bits, initial[1].bits);
  expect_q_untouched(qea);
}

TEST(QeaMigration, GlobalBestTracksStoredBests) {
  QeaSettings settings = six_in_two_groups(1, 100);
  settings.minimize = false;
  Qea qea(testing::bit_space(2, 12), settings);
  qea.tell({5, 3, 4, 9, 7, 9});  // ties for b go to the later individual
  EXPECT_EQ(qea.best().bits, qea.stored_bests()[5].bits);
  const auto batch = qea.ask();
  qea.tell({0, 0, 12, 0, 0, 0});
  EXPECT_EQ(qea.best().bits, batch[2].bits);
  EXPECT_EQ(qea.best().fitness, 12.0);
  EXPECT_EQ(stored_bits(qea)[0], batch[2].bits);  // local migration spread it in its group
}

}  // namespace
}  // namespace evocpg::qea

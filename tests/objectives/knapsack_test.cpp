#include "objectives/knapsack.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/eval/random.hpp"

namespace evocpg::qea {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using ::testing::ThrowsMessage;

class KnapsackFile : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& content) {
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() /
        ("evocpg_knapsack_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".txt");
    std::ofstream(path) << content;
    written_.push_back(path);
    return path;
  }
  void TearDown() override {
    for (const auto& path : written_) std::filesystem::remove(path);
  }

 private:
  std::vector<std::filesystem::path> written_;
};

TEST_F(KnapsackFile, ParsesItemsCommentsAndBlankLines) {
  const auto path = write("# weight profit\n\n3 8   # first\n  1.5\t6.5\n\n7 12\n");
  const KnapsackInstance instance = load_knapsack(path);
  EXPECT_EQ(instance.weights, (std::vector<double>{3.0, 1.5, 7.0}));
  EXPECT_EQ(instance.profits, (std::vector<double>{8.0, 6.5, 12.0}));
  EXPECT_DOUBLE_EQ(instance.capacity, 5.75);
  EXPECT_EQ(load_knapsack(path, 4.0).capacity, 4.0);
  EXPECT_THROW(load_knapsack(path, 0.0), std::invalid_argument);
}

TEST_F(KnapsackFile, ErrorsNameFileAndLine) {
  const auto not_two = write("1 6\n# ok\n2 7 9\n");
  EXPECT_THAT([&] { load_knapsack(not_two); },
              ThrowsMessage<std::runtime_error>(StartsWith(not_two.string() + ":3: ")));
  const auto one_number = write("\n4\n");
  EXPECT_THAT([&] { load_knapsack(one_number); },
              ThrowsMessage<std::runtime_error>(StartsWith(one_number.string() + ":2: ")));
  const auto text = write("1 six\n");
  EXPECT_THAT([&] { load_knapsack(text); },
              ThrowsMessage<std::runtime_error>(HasSubstr(":1: expected two numbers")));
  const auto zero_weight = write("1 6\n0 5\n");
  EXPECT_THAT([&] { load_knapsack(zero_weight); },
              ThrowsMessage<std::runtime_error>(
                  StartsWith(zero_weight.string() + ":2: weight must be positive")));
  const auto negative_weight = write("-2 5\n");
  EXPECT_THAT([&] { load_knapsack(negative_weight); },
              ThrowsMessage<std::runtime_error>(HasSubstr(":1: weight must be positive")));
  const auto empty = write("# nothing\n\n");
  EXPECT_THAT([&] { load_knapsack(empty); },
              ThrowsMessage<std::runtime_error>(HasSubstr("no items")));
  const std::filesystem::path missing = "/nonexistent/evocpg/knapsack.txt";
  EXPECT_THAT([&] { load_knapsack(missing); },
              ThrowsMessage<std::runtime_error>(StartsWith(missing.string() + ":0: cannot open")));
}

TEST(Knapsack, GeneratorFollowsHanAndKimAndIsReproducible) {
  const KnapsackInstance instance = generate_knapsack(250, 7);
  ASSERT_EQ(instance.size(), 250u);
  double total = 0.0;
  for (std::size_t i = 0; i < instance.size(); ++i) {
    EXPECT_GE(instance.weights[i], 1.0);
    EXPECT_LT(instance.weights[i], 10.0);
    EXPECT_EQ(instance.profits[i], instance.weights[i] + 5.0);
    total += instance.weights[i];
  }
  EXPECT_DOUBLE_EQ(instance.capacity, total / 2.0);

  const KnapsackInstance again = generate_knapsack(250, 7);
  EXPECT_EQ(again.weights, instance.weights);
  EXPECT_EQ(again.capacity, instance.capacity);
  EXPECT_NE(generate_knapsack(250, 8).weights, instance.weights);
}

TEST(Knapsack, ProfitAndWeightOfSelection) {
  const KnapsackInstance instance{{2.0, 3.0, 4.0}, {7.0, 8.0, 9.0}, 5.0};
  EXPECT_EQ(total_profit(instance, {1, 0, 1}), 16.0);
  EXPECT_EQ(total_weight(instance, {1, 0, 1}), 6.0);
  EXPECT_FALSE(is_feasible(instance, {1, 0, 1}));
  EXPECT_TRUE(is_feasible(instance, {1, 1, 0}));
  EXPECT_THROW(total_profit(instance, {1, 0}), std::invalid_argument);
}

void expect_repaired(const KnapsackInstance& instance, std::vector<std::uint8_t> bits,
                     std::uint64_t seed) {
  repair_knapsack(instance, bits, seed);
  ASSERT_LE(total_weight(instance, bits), instance.capacity) << "seed " << seed;
  // The fill phase stops only at an item that overfills, so the result is never empty here.
  ASSERT_GT(total_weight(instance, bits), 0.0) << "seed " << seed;
}

TEST(Knapsack, RepairAlwaysYieldsFeasibleSolution) {
  const KnapsackInstance instance = generate_knapsack(100, 3);
  Rng rng(99);
  for (std::uint64_t trial = 0; trial < 2000; ++trial) {
    std::vector<std::uint8_t> bits(instance.size());
    const double density = rng.uniform01();
    for (auto& bit : bits) bit = rng.uniform01() < density ? 1 : 0;
    expect_repaired(instance, bits, trial);
  }
  expect_repaired(instance, std::vector<std::uint8_t>(instance.size(), 1), 1);
  expect_repaired(instance, std::vector<std::uint8_t>(instance.size(), 0), 1);
}

TEST(Knapsack, RepairFillsAndThenUndoesTheOverfillingAddition) {
  // Everything fits except all three together: after the overfill is undone two items remain.
  const KnapsackInstance instance{{2.0, 2.0, 2.0}, {1.0, 1.0, 1.0}, 5.0};
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    std::vector<std::uint8_t> empty(3, 0);
    repair_knapsack(instance, empty, seed);
    EXPECT_EQ(total_weight(instance, empty), 4.0);
    std::vector<std::uint8_t> full(3, 1);
    repair_knapsack(instance, full, seed);
    EXPECT_EQ(total_weight(instance, full), 4.0);
  }
  // When every item fits nothing is removed.
  const KnapsackInstance roomy{{1.0, 1.0}, {1.0, 1.0}, 10.0};
  std::vector<std::uint8_t> bits{0, 0};
  repair_knapsack(roomy, bits, 4);
  EXPECT_EQ(bits, (std::vector<std::uint8_t>{1, 1}));
}

TEST(Knapsack, RepairIsDeterministicPerSeedAndUsableAsRepair) {
  const KnapsackInstance instance = generate_knapsack(80, 5);
  const Repair repair = knapsack_repair(instance);
  std::vector<std::uint8_t> a(instance.size(), 1);
  std::vector<std::uint8_t> b(instance.size(), 1);
  std::vector<std::uint8_t> c(instance.size(), 1);
  repair(a, 17);
  repair(b, 17);
  repair(c, 18);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_EQ(knapsack_search_space(instance).total_bits(), 80);
}

}  // namespace
}  // namespace evocpg::qea

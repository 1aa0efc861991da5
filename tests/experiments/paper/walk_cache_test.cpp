// The walks experiment robust keeps are reused only for the walks they are of: a controller
// with other values, other overrides (Fig. 8's gains, the engine) or other scenarios is walked
// again, an unchanged one (a resumed experiment's) is read back.
#include "experiments/paper/walk_cache.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "run/evocpg_schema.hpp"
#include "tests/core/store/command.hpp"

namespace evocpg::paper {
namespace {

namespace fs = std::filesystem;

config::Config fig8(const std::vector<std::string>& overrides) {
  return config::Config::load(fs::path(EVOCPG_SOURCE_DIR) / "configs/paper/fig8.yaml", overrides,
                              evocpg_schema());
}

std::vector<Scenario> pushes(double impulse) {
  std::vector<Scenario> scenarios(3);
  for (Scenario& s : scenarios) s.pushes.push_back(sim::Push{3.0, impulse, 0.1, {1.0, 0.0}});
  return scenarios;
}

TEST(WalkCache, TheKeyChangesWithWhatTheWalksDependOnAndNothingElse) {
  const std::vector<std::string> gains = {"feedback.enabled=true", "feedback.k2=-0.004",
                                          "sim.engine=mujoco"};
  const std::vector<double> values = {0.001, -0.002};
  const std::string key = walk_key(fig8(gains), values, pushes(1.0));
  EXPECT_EQ(walk_key(fig8(gains), values, pushes(1.0)), key);

  // Where the walks run is no part of what they are.
  std::vector<std::string> elsewhere = gains;
  elsewhere.push_back("evaluator.kind=local");
  EXPECT_EQ(walk_key(fig8(elsewhere), values, pushes(1.0)), key);

  std::vector<std::string> other_gain = gains;
  other_gain[1] = "feedback.k2=-0.0041";
  EXPECT_NE(walk_key(fig8(other_gain), values, pushes(1.0)), key);
  std::vector<std::string> bullet = gains;
  bullet[2] = "sim.engine=bullet";
  EXPECT_NE(walk_key(fig8(bullet), values, pushes(1.0)), key);
  const std::vector<double> one_bit_off = {0.001, std::nextafter(-0.002, 0.0)};
  EXPECT_NE(walk_key(fig8(gains), one_bit_off, pushes(1.0)), key);
  EXPECT_NE(walk_key(fig8(gains), values, pushes(1.5)), key);
  std::vector<Scenario> biased = pushes(1.0);
  biased[2].fsr.bias[1][3] = 0.25;
  EXPECT_NE(walk_key(fig8(gains), values, biased), key);
}

class WalkCacheFile : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::fresh_test_directory("evocpg-walk-cache"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(WalkCacheFile, OutcomesAreReadBackOnlyUnderTheirKeyAndCount) {
  const fs::path file = dir_ / "walks" / "cmaes-mujoco-heldout.json";
  EXPECT_FALSE(read_cached_walks(file, "a", 2));
  const nlohmann::json outcomes = {{{"fell", false}, {"f2", 12.5}},
                                   {{"fell", true}, {"f2", 900.0}}};
  write_cached_walks(file, "a", outcomes);
  const auto same = read_cached_walks(file, "a", 2);
  ASSERT_TRUE(same);
  EXPECT_EQ(*same, outcomes);
  EXPECT_FALSE(read_cached_walks(file, "b", 2));  // another controller under the same name
  EXPECT_FALSE(read_cached_walks(file, "a", 3));  // another set
}

// The walks of an experiment run before they carried a key say nothing of what they are of.
TEST_F(WalkCacheFile, AFileWithoutAKeyIsWalkedAgain) {
  const fs::path file = dir_ / "fig8-gains-mujoco-heldout.json";
  std::ofstream(file) << R"([{"fell": false, "f2": 12.5}, {"fell": true, "f2": 900.0}])" << '\n';
  EXPECT_FALSE(read_cached_walks(file, "a", 2));
  std::ofstream(file, std::ios::trunc) << R"({"key": "a", "outcomes": [)";  // torn
  EXPECT_FALSE(read_cached_walks(file, "a", 2));
}

}  // namespace
}  // namespace evocpg::paper

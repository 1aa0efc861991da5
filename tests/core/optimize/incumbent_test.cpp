// The best-so-far and end of a search that every optimiser keeps.
#include "core/optimize/incumbent.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace evocpg {
namespace {

TEST(Incumbent, AnythingButNaNBeatsNothingAndThenOnlyStrictlyBetterInTheDirection) {
  Incumbent minimum;
  EXPECT_FALSE(minimum.beaten_by(std::nan(""), true));
  EXPECT_TRUE(minimum.beaten_by(HUGE_VAL, true));
  minimum.set_best({{1}, {0.5}, 2.0});
  EXPECT_TRUE(minimum.beaten_by(1.0, true));
  EXPECT_FALSE(minimum.beaten_by(2.0, true));  // a tie keeps the earlier solution
  EXPECT_FALSE(minimum.beaten_by(3.0, true));
  EXPECT_FALSE(minimum.beaten_by(std::nan(""), true));
  EXPECT_TRUE(minimum.beaten_by(3.0, false));
  EXPECT_EQ(minimum.best("test").values, std::vector<double>{0.5});
}

TEST(Incumbent, BestBeforeAnyTellNamesTheOptimiser) {
  const Incumbent empty;
  EXPECT_FALSE(empty.has_best());
  try {
    empty.best("Qea::best");
    FAIL() << "no error";
  } catch (const std::logic_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("Qea::best: nothing evaluated yet"));
  }
}

TEST(Incumbent, RestoresWhatASavedStateHolds) {
  Incumbent restored;
  restored.restore(true, {{0, 1}, {1.0}, 4.0}, true, "budget reached");
  EXPECT_TRUE(restored.done());
  EXPECT_EQ(restored.termination_reason(), "budget reached");
  EXPECT_EQ(restored.best("x").fitness, 4.0);
  restored.restore(false, {{1}, {2.0}, 9.0}, false, "");
  EXPECT_FALSE(restored.has_best());
  EXPECT_FALSE(restored.done());
}

}  // namespace
}  // namespace evocpg

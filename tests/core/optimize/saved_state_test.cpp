// The layout every optimiser's saved state shares, written and read once for all of them.
#include "core/optimize/saved_state.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/optimize/incumbent.hpp"

namespace evocpg {
namespace {

// The least an optimiser of one's own writes: a counter of its own beside the shared fields.
class Counter final : public IncumbentOptimizer {
 public:
  explicit Counter(int step)
      : IncumbentOptimizer("Counter", "test.counter/1", space()), step_(step) {}

  int generation() const override { return told_; }
  const std::vector<Candidate>& ask() override { return batch_; }
  void tell(const std::vector<double>& fitness) override {
    ++told_;
    if (incumbent_.beaten_by(fitness.front(), true)) {
      incumbent_.set_best({{1, 0}, space_.decode({1, 0}), fitness.front()});
    }
    if (told_ == 3) incumbent_.finish("three tells");
  }

 private:
  static SearchSpace space() { return SearchSpace{{{"x", 0.0, 3.0, 2}}}; }
  nlohmann::json settings_json() const override { return {{"step", step_}}; }
  nlohmann::json save_fields() const override { return {{"told", told_}}; }
  void load_fields(const nlohmann::json& state) override {
    const int told = state.at("told").get<int>();
    if (told < 0) throw std::invalid_argument("Counter::load: negative count");
    told_ = told;
  }

  int step_;
  int told_ = 0;
  std::vector<Candidate> batch_{Candidate{0, {1, 0}, {2.0}}};
};

TEST(SavedState, HoldsTheSharedFieldsBesideTheOptimisersOwn) {
  Counter counter(2);
  nlohmann::json state = counter.save();
  EXPECT_EQ(state.at("format"), "test.counter/1");
  EXPECT_EQ(state.at("settings"), (nlohmann::json{{"step", 2}}));
  EXPECT_TRUE(state.at("best").is_null());
  EXPECT_EQ(state.at("done"), false);
  EXPECT_EQ(state.at("termination_reason"), "");
  EXPECT_EQ(state.at("told"), 0);

  for (int i = 0; i < 3; ++i) counter.tell({5.0 - i});
  state = counter.save();
  EXPECT_EQ(state.at("best"), (nlohmann::json{{"bits", "10"}, {"fitness", 3.0}}));
  EXPECT_EQ(state.at("done"), true);
  EXPECT_EQ(state.at("termination_reason"), "three tells");
}

TEST(SavedState, ALoadedOptimiserAnswersAsTheSavedOne) {
  Counter counter(2);
  counter.tell({4.0});
  Counter loaded(2);
  loaded.load(nlohmann::json::parse(counter.save().dump()));
  EXPECT_EQ(loaded.save(), counter.save());
  ASSERT_TRUE(loaded.has_best());
  EXPECT_EQ(loaded.best().values, std::vector<double>{2.0});
  EXPECT_EQ(loaded.best().fitness, 4.0);
}

TEST(SavedState, RefusesAnotherFormatOrOtherSettingsAndKeepsItsOwnState) {
  Counter counter(2);
  counter.tell({4.0});
  const nlohmann::json state = counter.save();

  Counter other(3);
  try {
    other.load(state);
    FAIL() << "loaded a state of other settings";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(
                              "Counter::load: state was saved with another setting of step"));
  }
  EXPECT_FALSE(other.has_best());

  nlohmann::json renamed = state;
  renamed["format"] = "test.counter/2";
  EXPECT_THROW(Counter(2).load(renamed), std::invalid_argument);

  // The optimiser's own fields refused: nothing changes, the shared ones included.
  nlohmann::json negative = state;
  negative["told"] = -1;
  Counter fresh(2);
  EXPECT_THROW(fresh.load(negative), std::invalid_argument);
  EXPECT_FALSE(fresh.has_best());
  EXPECT_EQ(fresh.generation(), 0);
}

TEST(SavedState, AValuesOnlyBestIsWrittenAsValuesAndMustFitTheSpace) {
  const SearchSpace space{{{"x", 0.0, 1.0, 8}, {"y", 0.0, 1.0, 8}}};
  const nlohmann::json values = {{"best", {{"values", {0.25, 0.5}}, {"fitness", "inf"}}}};
  const auto best = saved_best(values, space);
  ASSERT_TRUE(best.has_value());
  EXPECT_TRUE(best->bits.empty());
  EXPECT_EQ(best->values, (std::vector<double>{0.25, 0.5}));
  EXPECT_TRUE(std::isinf(best->fitness));

  const nlohmann::json short_values = {{"best", {{"values", {0.25}}, {"fitness", 1.0}}}};
  EXPECT_THROW(saved_best(short_values, space), std::invalid_argument);
  const nlohmann::json bad_bits = {{"best", {{"bits", "012"}, {"fitness", 1.0}}}};
  EXPECT_THROW(saved_best(bad_bits, space), std::invalid_argument);
}

}  // namespace
}  // namespace evocpg

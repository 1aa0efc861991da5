// The time left of a run, as the progress line of `run` and `evocpg status` show it.
#include "run/eta.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/eval/local_evaluator.hpp"
#include "objectives/dejong.hpp"
#include "run/progress.hpp"

namespace evocpg {
namespace {

TEST(Eta, OfASweepSharesThePointsTimeAmongThePointsRunningAtOnce) {
  // Four points at once, 20 s left each at the pace they have while sharing the pool, and four
  // pending ones of 40 s at that pace: 20 s, then 40 s.
  EXPECT_EQ(sweep_eta_seconds(4 * 20.0 + 4 * 40.0, 4), 60.0);
  // One point at a time (a sweep without --concurrent), or none running (a stopped sweep):
  // the points one after another.
  EXPECT_EQ(sweep_eta_seconds(50.0, 1), 50.0);
  EXPECT_EQ(sweep_eta_seconds(50.0, 0), 50.0);
  EXPECT_TRUE(std::isnan(sweep_eta_seconds(std::nan(""), 3)));
}

TEST(Eta, IsTheRemainingGenerationsAtTheRecentGenerationsPace) {
  // Slow generations long ago no longer count: only the last eta_recent_generations do.
  std::vector<double> times(5, 10.0);
  times.insert(times.end(), eta_recent_generations, 2.0);
  EXPECT_EQ(eta_seconds(times, 3), 6.0);
  const std::vector<double> few{1.0, 3.0};
  EXPECT_EQ(eta_seconds(few, 4), 8.0);
}

TEST(Eta, IsZeroWhenNothingRemainsAndUnknownWithoutAPace) {
  EXPECT_EQ(eta_seconds(std::vector<double>{4.0}, 0), 0.0);
  EXPECT_TRUE(std::isnan(eta_seconds({}, 5)));
  EXPECT_EQ(format_duration(eta_seconds({}, 5)), "?");
}

std::string printed(std::FILE* file) {
  std::rewind(file);
  std::string text;
  for (int c = std::fgetc(file); c != EOF; c = std::fgetc(file)) text += static_cast<char>(c);
  return text;
}

TEST(Eta, TheProgressLineShowsIt) {
  const DeJongObjective objective(DeJongFunction::kSphere, false);
  const LocalEvaluator evaluator(objective, 1);
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  ProgressReporter progress(20, evaluator, false, out);
  std::vector<double> times;
  for (int g = 0; g < 14; ++g) {
    const double wall = g < 4 ? 100.0 : 30.0;
    times.push_back(wall);
    progress.report({g, 1.0, 2.0, 10, wall, 0});
  }
  const std::string text = printed(out);
  std::fclose(out);
  const std::string last = text.substr(text.rfind("gen "));
  // 6 generations left at 30 s: 3:00, where the mean of every generation would give 5:00.
  EXPECT_EQ(format_duration(eta_seconds(times, 20 - 14)), "3:00");
  EXPECT_NE(last.find("ETA 3:00\n"), std::string::npos) << last;
}

}  // namespace
}  // namespace evocpg

#include "cpg/cpg_controller.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "cpg/cpg_trace.hpp"

namespace evocpg::cpg {
namespace {

CpgModel default_model() {
  const CpgModelResult built = make_cpg_model(MatsuokaParams{}, GaitParams{});
  EXPECT_TRUE(built.model.has_value()) << built.reason;
  return *built.model;
}

TEST(CpgModel, TakesTheAmplitudeFromTheLimitCycle) {
  const CpgModel model = default_model();
  EXPECT_NEAR(model.gait.amplitude_12, 1.0, 1e-3);
  EXPECT_EQ(model.gait.amplitude_12, model.limit_cycle.amplitude_12);
}

TEST(CpgModel, NetworkWithoutOscillationIsReported) {
  MatsuokaParams dead;
  dead.w1 = 0.0;
  dead.w2 = -8.0;
  const CpgModelResult built = make_cpg_model(dead, GaitParams{});
  EXPECT_FALSE(built.model.has_value());
  EXPECT_EQ(built.status, EvalStatus::no_oscillation);
}

TEST(CpgController, ZeroFeedsReproduceTheOpenLoopTrace) {
  const CpgModel model = default_model();
  const auto rows = open_loop_trace(model, 2.0, 1e-3);
  CpgController controller(model);
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const GaitPose& pose = controller.step(CpgFeeds{}, 1e-3);
    ASSERT_EQ(pose.pxl, rows[k].pose.pxl);
    ASSERT_EQ(pose.pzr, rows[k].pose.pzr);
  }
  EXPECT_NEAR(controller.time(), 2.0, 1e-9);
}

TEST(CpgController, FeedsChangeTheRhythm) {
  const CpgModel model = default_model();
  CpgController free_running(model);
  CpgController pushed(model);
  CpgFeeds feeds{};
  feeds[0] = 0.5;
  feeds[1] = -0.5;
  for (int k = 0; k < 500; ++k) {
    free_running.step(CpgFeeds{}, 1e-3);
    pushed.step(feeds, 1e-3);
  }
  const CpgVector a = free_running.outputs();
  const CpgVector b = pushed.outputs();
  EXPECT_GT(b[0] - b[1], a[0] - a[1] + 0.05);  // feed_1 excites neuron 1 (eq 1)
}

TEST(CpgTrace, WritesOneCsvLinePerRow) {
  const auto rows = open_loop_trace(default_model(), 0.01, 1e-3);
  ASSERT_EQ(rows.size(), 11u);
  EXPECT_EQ(rows.front().t, 0.0);
  std::ostringstream csv;
  write_trace_csv(csv, rows);
  const std::string text = csv.str();
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "t,y1,y2,y3,y4,y5,y6,y7,y8,pzl,pzr,pxl,pxr,py,theta_l,theta_r,ds");
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 12);
  // Table II start: y1 = y2 = 0.3055 and double support (u_z = 0.4 by default).
  const std::string first = text.substr(text.find('\n') + 1);
  EXPECT_EQ(first.substr(0, first.find(',', 2)), "0,0.3055");
  EXPECT_EQ(first.substr(first.find('\n') - 1, 1), "1");
}

}  // namespace
}  // namespace evocpg::cpg

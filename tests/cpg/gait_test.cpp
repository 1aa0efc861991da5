#include "cpg/gait.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "cpg/cpg_controller.hpp"
#include "cpg/cpg_trace.hpp"

namespace evocpg::cpg {
namespace {

CpgModel model_for(double uz, std::optional<double> ux = std::nullopt) {
  GaitParams gait;
  gait.uz = uz;
  gait.ux = ux;
  gait.a_theta = 0.2;
  const CpgModelResult built = make_cpg_model(MatsuokaParams{}, gait);
  EXPECT_TRUE(built.model.has_value()) << built.reason;
  return *built.model;
}

double d12(const TraceRow& row) {
  return row.y[0] - row.y[1];
}
double d34(const TraceRow& row) {
  return row.y[2] - row.y[3];
}

// Branch of eqs 13-16 that each foot coordinate uses, so that a change marks a switch.
std::array<int, 4> branches(const TraceRow& row, double uz, double ux) {
  const double d = d12(row);
  return {d > uz ? 0 : (d >= 0.0 ? 1 : 2), d < -uz ? 0 : (d <= 0.0 ? 1 : 2),
          d > ux ? 0 : (d >= 0.0 ? 1 : 2), d < -ux ? 0 : (d <= 0.0 ? 1 : 2)};
}

std::array<double, 4> coordinates(const GaitPose& p) {
  return {p.pzl, p.pzr, p.pxl, p.pxr};
}

struct StepChanges {
  std::array<double, 4> at_switches{};
  std::array<double, 4> elsewhere{};
};

// Largest per-step change of each ankle coordinate over [from, to), separately for steps at
// which a branch of eqs 13-16 changes (or y1 - y2 crosses 0, where A'_x is updated).
StepChanges step_changes(const std::vector<TraceRow>& rows, double uz, double ux, double from,
                         double to) {
  StepChanges out;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (rows[k].t < from || rows[k].t >= to) continue;
    const bool zero_crossing = (d12(rows[k - 1]) < 0.0) != (d12(rows[k]) < 0.0);
    const bool switched =
        zero_crossing || branches(rows[k], uz, ux) != branches(rows[k - 1], uz, ux);
    const auto a = coordinates(rows[k - 1].pose);
    const auto b = coordinates(rows[k].pose);
    for (std::size_t i = 0; i < 4; ++i) {
      double& slot = switched ? out.at_switches[i] : out.elsewhere[i];
      slot = std::max(slot, std::abs(b[i] - a[i]));
    }
  }
  return out;
}

TEST(Gait, ContinuousAcrossEveryBranchSwitchOnTheLimitCycle) {
  for (const double uz : {0.0, 0.2, 0.4, 0.6}) {
    const CpgModel model = model_for(uz);
    const double period = model.limit_cycle.period;
    const double step_length = 2.0 * model.gait.params.ax * model.gait.amplitude_12;
    // After the 20 tau transient that f1 also discards, three cycles.
    const double end = 20.0 + 3.0 * period;
    // At a 1 kHz control rate no switch moves an ankle more than an ordinary step does.
    const StepChanges control_rate =
        step_changes(open_loop_trace(model, end, 1e-3), uz, uz, 20.0, end);
    // At 10 kHz what remains is the true discontinuity: none for eqs 13-14; for eqs 15-16 the
    // entry and exit values of y3 - y4 differ slightly because y1 - y2 rests at exactly 0
    // while both neurons 1 and 2 are silent (2% of the cycle), which breaks the time symmetry
    // of the band; the jump 2 A'_x (e_exit - P'_x) is about 0.1% of the step length.
    const StepChanges fine = step_changes(open_loop_trace(model, end, 1e-4), uz, uz, 20.0, end);
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_GT(control_rate.elsewhere[i], 0.0);
      EXPECT_LE(control_rate.at_switches[i], 1.5 * control_rate.elsewhere[i])
          << "u_z = " << uz << ", coordinate " << i;
      const double allowed = fine.elsewhere[i] + (i < 2 ? 0.0 : 2e-3 * step_length);
      EXPECT_LE(fine.at_switches[i], 1.5 * allowed) << "u_z = " << uz << ", coordinate " << i;
    }
  }
}

TEST(Gait, FirstCycleJumpsStaySmall) {
  // Off the limit cycle (the Table II start settles over a few cycles) entry and exit values
  // of y3 - y4 differ, and eqs 15-16 jump by 2 A'_x times that difference.
  const double dt = 1e-4;
  const CpgModel model = model_for(0.4);
  const double period = model.limit_cycle.period;
  const auto rows = open_loop_trace(model, period, dt);
  const StepChanges c = step_changes(rows, 0.4, 0.4, 0.0, period);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_LT(c.at_switches[i], 1e-3) << "coordinate " << i;
  // Vertical eqs 13-14 are continuous everywhere, also off the limit cycle.
  EXPECT_LE(c.at_switches[0], 1.5 * c.elsewhere[0]);
  EXPECT_LE(c.at_switches[1], 1.5 * c.elsewhere[1]);
}

TEST(Gait, StartsContinuousWithEquationsSixAndSeven) {
  const CpgModel model = model_for(0.4);
  const CpgController controller(model);
  const CpgVector y = controller.outputs();
  const double e0 = y[2] - y[3];
  // Printed eq 6 is -A_x e; the forward-positive frame negates it.
  EXPECT_NEAR(controller.pose().pxl, model.gait.params.ax * e0, 1e-12);
  EXPECT_NEAR(controller.pose().pxr, -model.gait.params.ax * e0, 1e-12);
  EXPECT_EQ(controller.pose().pzl, controller.pose().pzr);
  EXPECT_TRUE(controller.pose().double_support);
}

std::vector<TraceRow> steady_rows(const CpgModel& model, double dt) {
  auto rows = open_loop_trace(model, 20.0 + 3.0 * model.limit_cycle.period, dt);
  rows.erase(rows.begin(),
             std::find_if(rows.begin(), rows.end(), [](const TraceRow& r) { return r.t >= 20.0; }));
  return rows;
}

TEST(Gait, StepHeightDoesNotDependOnTheBand) {
  const double expected = 2.0 * GaitParams{}.az;  // 2 A_z A_12 with A_12 = 1
  for (const double uz : {0.0, 0.2, 0.4, 0.6}) {
    const auto rows = steady_rows(model_for(uz), 1e-3);
    double height = 0.0;
    for (const TraceRow& r : rows) height = std::max(height, r.pose.pzr - r.pose.pzl);
    EXPECT_NEAR(height, expected, 1e-4) << "u_z = " << uz;
  }
}

TEST(Gait, StepLengthDoesNotDependOnTheBandAndFeetStayPlantedInDoubleSupport) {
  const double expected = 2.0 * GaitParams{}.ax;  // 2 A_x A_12 between the feet
  for (const double ux : {0.0, 0.2, 0.4, 0.6}) {
    const CpgModel model = model_for(0.4, ux);
    const auto rows = steady_rows(model, 1e-4);
    int crossings = 0;
    double slide = 0.0;
    for (std::size_t k = 1; k < rows.size(); ++k) {
      const double separation = rows[k].pose.pxl - rows[k].pose.pxr;
      if ((d12(rows[k - 1]) < 0.0) != (d12(rows[k]) < 0.0)) {
        EXPECT_NEAR(std::abs(separation), expected, 1e-4) << "u_x = " << ux;
        ++crossings;
      }
      if (std::abs(d12(rows[k])) < ux && std::abs(d12(rows[k - 1])) < ux) {
        const double previous = rows[k - 1].pose.pxl - rows[k - 1].pose.pxr;
        slide = std::max(slide, std::abs(separation - previous));
      }
    }
    EXPECT_GE(crossings, 5);
    EXPECT_LT(slide, 1e-6) << "u_x = " << ux;  // both feet move together with the pelvis
  }
}

TEST(Gait, WalksTowardsPositiveX) {
  const double uz = 0.4;
  const auto rows = steady_rows(model_for(uz), 1e-3);
  // Over each right stance (y1 - y2 > u_z, left lifted) the right ankle moves back relative to
  // the pelvis and the lifted left ankle forwards, each by about the step length.
  int stances = 0;
  std::size_t start = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const bool inside = d12(rows[k]) > uz;
    const bool was_inside = d12(rows[k - 1]) > uz;
    if (inside && !was_inside) start = k;
    if (inside) {
      EXPECT_LT(rows[k].pose.pzl, rows[k].pose.pzr);
    }
    if (!inside && was_inside && start > 0) {
      const GaitPose& begin = rows[start].pose;
      const GaitPose& end = rows[k - 1].pose;
      EXPECT_LT(end.pxr - begin.pxr, -GaitParams{}.ax);
      EXPECT_GT(end.pxl - begin.pxl, 2.0 * GaitParams{}.ax);
      ++stances;
    }
  }
  EXPECT_GE(stances, 2);
}

TEST(Gait, WithoutBandsItIsEquationsFourToSeven) {
  const CpgModel model = model_for(0.0);
  const GaitParams& p = model.gait.params;
  for (const TraceRow& r : open_loop_trace(model, 5.0, 1e-3)) {
    const double d = d12(r);
    const double e = d34(r);
    EXPECT_NEAR(r.pose.pzl, p.zc - p.az * d, 1e-12);  // eq 4
    EXPECT_NEAR(r.pose.pzr, p.zc + p.az * d, 1e-12);  // eq 5
    EXPECT_NEAR(r.pose.pxl, p.ax * e, 1e-12);         // eq 6, negated to walk towards +x
    EXPECT_NEAR(r.pose.pxr, -p.ax * e, 1e-12);        // eq 7, negated
    EXPECT_FALSE(r.pose.double_support);
  }
}

TEST(Gait, LateralArmsAndDoubleSupportFlag) {
  const CpgModel model = model_for(0.4);
  const GaitParams& p = model.gait.params;
  for (const TraceRow& r : open_loop_trace(model, 3.0, 1e-3)) {
    EXPECT_DOUBLE_EQ(r.pose.py, p.ay * (r.y[4] - r.y[5]));            // eq 8
    EXPECT_DOUBLE_EQ(r.pose.theta_l, p.a_theta * (r.y[6] - r.y[7]));  // eq 9
    EXPECT_DOUBLE_EQ(r.pose.theta_r, -r.pose.theta_l);                // eq 10
    EXPECT_EQ(r.pose.double_support, std::abs(d12(r)) < 0.4);
    if (r.pose.double_support) {
      EXPECT_DOUBLE_EQ(r.pose.pzl, r.pose.pzr);
    }
  }
}

TEST(GaitModel, BandAtOrAboveTheAmplitudeIsInvalid) {
  GaitParams gait;
  gait.uz = 1.0;
  const GaitModelResult at = make_gait_model(gait, 1.0);
  EXPECT_FALSE(at.model.has_value());
  EXPECT_FALSE(at.invalid_reason.empty());
  gait.uz = 0.4;
  gait.ux = 1.5;
  EXPECT_FALSE(make_gait_model(gait, 1.0).model.has_value());
  gait.ux.reset();
  const GaitModelResult ok = make_gait_model(gait, 1.0);
  ASSERT_TRUE(ok.model.has_value());
  EXPECT_DOUBLE_EQ(ok.model->scaled_az, gait.az / 0.6);
  EXPECT_DOUBLE_EQ(ok.model->ux, 0.4);

  GaitParams too_wide;
  too_wide.uz = 1.2;
  const CpgModelResult built = make_cpg_model(MatsuokaParams{}, too_wide);
  EXPECT_FALSE(built.model.has_value());
  EXPECT_EQ(built.status, EvalStatus::invalid);
}

}  // namespace
}  // namespace evocpg::cpg

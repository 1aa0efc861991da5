// The walking rollout (eqs 1-24 on HSR-IX in both engines): scoring, failure statuses, determinism,
// and the paper's double-support claim on short walks.
#include "sim/walk.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "cpg/cpg_controller.hpp"
#include "tests/sim/hsr_ix.hpp"

namespace evocpg::sim {
namespace {

using ::testing::HasSubstr;

// Fig. 7's CPG (A_x = 1.5 cm, A_y = 3 cm, A_z = 1 cm, A_tau = 1) with the given u_z.
cpg::CpgModel fig7_cpg(double uz) {
  cpg::GaitParams gait;
  gait.ax = 0.015;
  gait.ay = 0.03;
  gait.az = 0.01;
  gait.uz = uz;
  const cpg::CpgModelResult built = cpg::make_cpg_model(cpg::MatsuokaParams{}, gait);
  EXPECT_TRUE(built.model.has_value()) << built.reason;
  return *built.model;
}

WalkSettings short_walk(double seconds, Engine engine) {
  WalkSettings s;
  s.world.engine = engine;
  s.world.bullet.iterations = 50;
  s.duration = seconds;
  return s;
}

Evaluation without_wall_times(Evaluation e) {
  e.metrics.erase("wall_time");
  e.metrics.erase("wall_time_physics");
  return e;
}

// What both engines must give alike: the paper's claims, scoring, determinism, statuses.
class EveryEngine : public ::testing::TestWithParam<Engine> {
 protected:
  WalkSettings short_walk(double seconds) const { return sim::short_walk(seconds, GetParam()); }
};

INSTANTIATE_TEST_SUITE_P(Walk, EveryEngine, ::testing::Values(Engine::bullet, Engine::mujoco),
                         [](const ::testing::TestParamInfo<Engine>& info) {
                           return info.param == Engine::bullet ? "Bullet" : "Mujoco";
                         });

TEST_P(EveryEngine, IsBitIdenticalForTheSameInputs) {
  const cpg::CpgModel cpg = fig7_cpg(0.4);
  WalkSettings settings = short_walk(2.0);
  settings.feedback_enabled = true;
  settings.gains = {0.002, -0.001, 0.001, 0.0005, 0.001};
  const Evaluation a = without_wall_times(walk(hsr_ix(), cpg, settings).evaluation);
  const Evaluation b = without_wall_times(walk(hsr_ix(), cpg, settings).evaluation);
  EXPECT_EQ(a.fitness, b.fitness);
  EXPECT_EQ(a.metrics, b.metrics);
  settings.gains.k1 = 0.003;
  EXPECT_NE(without_wall_times(walk(hsr_ix(), cpg, settings).evaluation).fitness, a.fitness);
}

// The paper's claim (Fig. 7): u_z = 0.4 walks with more than 20 % double support; u_z = 0 has
// under 5 % and, on this robot, falls within its first steps.
TEST_P(EveryEngine, DoubleSupportBandMakesTheWalk) {
  const Evaluation banded = walk(hsr_ix(), fig7_cpg(0.4), short_walk(8.0)).evaluation;
  EXPECT_EQ(banded.status, EvalStatus::ok);
  EXPECT_EQ(banded.metrics.at("fell"), 0.0);
  EXPECT_GT(banded.metrics.at("ds_fraction"), 0.20);
  EXPECT_GT(banded.metrics.at("distance_forward"), 0.8 * banded.metrics.at("distance_commanded"));
  EXPECT_LT(std::abs(banded.metrics.at("heading_drift")), 5.0);
  EXPECT_LT(banded.fitness, 1000.0);

  const Evaluation plain = walk(hsr_ix(), fig7_cpg(0.0), short_walk(8.0)).evaluation;
  EXPECT_LT(plain.metrics.at("ds_fraction"), 0.05);
  EXPECT_EQ(plain.metrics.at("fell"), 1.0);
  EXPECT_THAT(plain.reason, HasSubstr("fell after"));
  // Eq 24's penalty: any fall costs more than the penalty itself.
  EXPECT_GT(plain.fitness, 1000.0);
}

TEST_P(EveryEngine, EquationTwentyFourSumsSampledAttitude) {
  const Evaluation e = walk(hsr_ix(), fig7_cpg(0.4), short_walk(2.0)).evaluation;
  const double samples = 2.0 / 0.01;
  EXPECT_NEAR(e.metrics.at("pitch_abs_mean"), e.metrics.at("f_p") / samples * 180.0 / M_PI, 1e-9);
  EXPECT_NEAR(e.metrics.at("roll_abs_mean"), e.metrics.at("f_r") / samples * 180.0 / M_PI, 1e-9);
  EXPECT_DOUBLE_EQ(e.fitness, 5.0 * e.metrics.at("f_p") + 1.0 * e.metrics.at("f_r"));
  EXPECT_DOUBLE_EQ(e.metrics.at("sim_time"), 2.0);
}

TEST_P(EveryEngine, AHardLateralPushFellsTheRobotAndASoftOneDoesNot) {
  const cpg::CpgModel cpg = fig7_cpg(0.4);
  WalkSettings settings = short_walk(5.0);
  const Evaluation unpushed = without_wall_times(walk(hsr_ix(), cpg, settings).evaluation);
  settings.pushes = {Push{2.0, 0.0, 0.1}};  // a push of no impulse changes nothing
  EXPECT_EQ(without_wall_times(walk(hsr_ix(), cpg, settings).evaluation).metrics, unpushed.metrics);
  settings.pushes = {Push{2.0, 0.3, 0.1}};
  const Evaluation soft = walk(hsr_ix(), cpg, settings).evaluation;
  EXPECT_EQ(soft.metrics.at("fell"), 0.0);
  EXPECT_NE(soft.fitness, unpushed.fitness);
  settings.pushes = {Push{2.0, 3.0, 0.1}};
  const Evaluation hard = walk(hsr_ix(), cpg, settings).evaluation;
  EXPECT_EQ(hard.metrics.at("fell"), 1.0);
  EXPECT_GT(hard.metrics.at("time_walked"), 2.0);  // it fell after the push, not before
}

// A push's direction is in the robot's start frame: as it ends, the pelvis has moved along
// it from where it is without the push; pushes under way at once add up.
TEST_P(EveryEngine, PushesComeFromTheirDirectionAndAddUp) {
  const cpg::CpgModel cpg = fig7_cpg(0.4);
  WalkSettings settings = short_walk(3.0);
  settings.record_trace = true;
  const auto pelvis_at = [](const WalkResult& result, double t) {
    for (const WalkSample& sample : result.trace) {
      if (sample.t >= t) return sample.pelvis;
    }
    return result.trace.back().pelvis;
  };
  const auto walked = [&](std::vector<Push> pushes) {
    settings.pushes = std::move(pushes);
    return walk(hsr_ix(), cpg, settings);
  };
  const WalkResult none = walked({});
  // The start heading is +x, so the start frame is the world's horizontal plane.
  for (const Eigen::Vector2d& direction :
       {Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(-1.0, 0.0), Eigen::Vector2d(0.0, 1.0),
        Eigen::Vector2d(0.0, -1.0), Eigen::Vector2d(0.6, 0.8)}) {
    const WalkResult pushed = walked({Push{2.0, 1.5, 0.1, direction}});
    const Eigen::Vector3d moved = pelvis_at(pushed, 2.1) - pelvis_at(none, 2.1);
    const Eigen::Vector2d horizontal(moved.x(), moved.y());
    EXPECT_GT(horizontal.dot(direction), 0.002) << direction.transpose();
    EXPECT_GT(horizontal.dot(direction), 0.8 * horizontal.norm()) << direction.transpose();
  }
  // Two pushes of half the impulse at once are the one push.
  const Evaluation whole = without_wall_times(walked({Push{2.0, 0.6, 0.1, {0.0, 1.0}}}).evaluation);
  const Evaluation halves = without_wall_times(
      walked({Push{2.0, 0.3, 0.1, {0.0, 1.0}}, Push{2.0, 0.3, 0.1, {0.0, 1.0}}}).evaluation);
  EXPECT_EQ(halves.metrics, whole.metrics);
  // Pushes at two moments both act.
  const Evaluation twice = without_wall_times(
      walked({Push{1.0, 0.6, 0.1, {0.0, 1.0}}, Push{2.0, 0.6, 0.1, {0.0, 1.0}}}).evaluation);
  EXPECT_NE(twice.metrics, whole.metrics);
}

// A late controller and a wrong sensor are disturbances: nothing at zero, a different walk
// otherwise, the same walk for the same error.
TEST_P(EveryEngine, ControlDelayAndFsrErrorsChangeTheWalkOnlyWhenThere) {
  const cpg::CpgModel cpg = fig7_cpg(0.4);
  WalkSettings settings = short_walk(2.0);
  settings.feedback_enabled = true;
  settings.gains = {0.002, -0.002, -0.002, 0.001, -0.002};
  const auto walked = [&] { return without_wall_times(walk(hsr_ix(), cpg, settings).evaluation); };
  const Evaluation exact = walked();
  settings.fsr_error = FsrError{0.0, {}, 7};
  EXPECT_EQ(walked().metrics, exact.metrics);
  settings.control_delay = 0;
  EXPECT_EQ(walked().metrics, exact.metrics);

  settings.control_delay = 5;
  const Evaluation late = walked();
  EXPECT_NE(late.metrics, exact.metrics);
  EXPECT_EQ(walked().metrics, late.metrics);
  settings.control_delay = 0;

  settings.fsr_error.noise = 2.0;
  const Evaluation noisy = walked();
  EXPECT_NE(noisy.metrics, exact.metrics);
  EXPECT_EQ(walked().metrics, noisy.metrics);
  settings.fsr_error.seed = 8;
  EXPECT_NE(walked().metrics, noisy.metrics);
  settings.fsr_error = FsrError{};
  settings.fsr_error.bias[0][0] = 3.0;
  EXPECT_NE(walked().metrics, exact.metrics);
  // Without feedback the controller reads no FSR: its error cannot matter.
  settings.feedback_enabled = false;
  const Evaluation open_loop = walked();
  settings.fsr_error = FsrError{};
  EXPECT_EQ(walked().metrics, open_loop.metrics);
}

// A model heavier or weaker than the controller believes walks differently; an error of
// nothing is the model itself.
TEST_P(EveryEngine, AModelErrorChangesTheWalk) {
  const cpg::CpgModel cpg = fig7_cpg(0.4);
  const WalkSettings settings = short_walk(2.0);
  const auto robot = hsr_ix();
  const Evaluation exact = without_wall_times(walk(robot, cpg, settings).evaluation);
  const auto same = std::make_shared<const RobotModel>(robot->with_error(ModelError{}));
  EXPECT_EQ(without_wall_times(walk(same, cpg, settings).evaluation).metrics, exact.metrics);
  ModelError heavier;
  heavier.link_mass_scale.assign(static_cast<std::size_t>(robot->link_count()), 1.15);
  const auto heavy = std::make_shared<const RobotModel>(robot->with_error(heavier));
  EXPECT_NEAR(heavy->total_mass(), 1.15 * robot->total_mass(), 1e-9);
  EXPECT_NE(without_wall_times(walk(heavy, cpg, settings).evaluation).metrics, exact.metrics);
  const auto weak = std::make_shared<const RobotModel>(robot->with_error(ModelError{{}, 0.5}));
  EXPECT_EQ(weak->joint(0).effort, 0.5 * robot->joint(0).effort);
  EXPECT_NE(without_wall_times(walk(weak, cpg, settings).evaluation).metrics, exact.metrics);
  EXPECT_THROW((void)robot->with_error(ModelError{{1.0}, 1.0}), std::invalid_argument);
  EXPECT_THROW((void)robot->with_error(ModelError{{}, 0.0}), std::invalid_argument);
}

TEST_P(EveryEngine, WalksUpAndDownATwoDegreeSlope) {
  for (const double slope : {0.0349, -0.0349}) {
    WalkSettings settings = short_walk(5.0);
    settings.world.ground_slope = slope;
    const Evaluation e = walk(hsr_ix(), fig7_cpg(0.4), settings).evaluation;
    EXPECT_EQ(e.metrics.at("fell"), 0.0) << slope;
    EXPECT_GT(e.metrics.at("distance_forward"), 0.15) << slope;
  }
}

// A slope rising behind the robot (direction pi) is the downhill slope of the walking
// direction, and one rising to a side makes the robot drift down it.
TEST_P(EveryEngine, ASlopeRisesTowardsItsDirection) {
  WalkSettings downhill = short_walk(3.0);
  downhill.world.ground_slope = -0.0349;
  WalkSettings behind = short_walk(3.0);
  behind.world.ground_slope = 0.0349;
  behind.world.ground_slope_direction = M_PI;
  const Evaluation a = walk(hsr_ix(), fig7_cpg(0.4), downhill).evaluation;
  const Evaluation b = walk(hsr_ix(), fig7_cpg(0.4), behind).evaluation;
  EXPECT_NEAR(a.metrics.at("distance_forward"), b.metrics.at("distance_forward"), 2e-3);
  EXPECT_NEAR(a.metrics.at("distance_lateral"), b.metrics.at("distance_lateral"), 2e-3);

  WalkSettings left = short_walk(3.0);
  left.world.ground_slope = 0.0349;
  left.world.ground_slope_direction = M_PI / 2;  // rising to the robot's left
  WalkSettings right = left;
  right.world.ground_slope_direction = -M_PI / 2;
  const double drift_left =
      walk(hsr_ix(), fig7_cpg(0.4), left).evaluation.metrics.at("distance_lateral");
  const double drift_right =
      walk(hsr_ix(), fig7_cpg(0.4), right).evaluation.metrics.at("distance_lateral");
  EXPECT_LT(drift_left, drift_right);
}

// What scripts/animate_walk.py draws: every link's origin, the feet on the ground and the
// head above the pelvis.
TEST_P(EveryEngine, TraceRecordsEveryLinkOrigin) {
  WalkSettings settings = short_walk(0.5);
  settings.record_trace = true;
  const WalkResult result = walk(hsr_ix(), fig7_cpg(0.4), settings);
  ASSERT_FALSE(result.trace.empty());
  const RobotModel& model = *hsr_ix();
  const int left_foot = *model.find_link("l_foot");
  const int head = *model.find_link("head");
  for (const WalkSample& sample : result.trace) {
    ASSERT_EQ(sample.link_origins.size(), static_cast<std::size_t>(model.link_count()));
    EXPECT_LT(sample.link_origins[static_cast<std::size_t>(left_foot)].z(), 0.06);
    EXPECT_GT(sample.link_origins[static_cast<std::size_t>(head)].z(),
              sample.link_origins[0].z() + 0.1);
  }
}

TEST_P(EveryEngine, ExplodingPhysicsIsAStatusNotACrash) {
  WalkSettings settings = short_walk(1.0);
  settings.world.divergence.max_base_speed = 1e-9;  // any motion counts as a blow-up
  settings.settle = 0.0;
  const Evaluation e = walk(hsr_ix(), fig7_cpg(0.4), settings).evaluation;
  EXPECT_EQ(e.status, EvalStatus::physics_diverged);
  EXPECT_THAT(e.reason, HasSubstr("base speed"));
  EXPECT_DOUBLE_EQ(e.fitness, 2.0 * settings.fall_penalty);
}

TEST_P(EveryEngine, ControlPeriodMustBeWholePhysicsSteps) {
  WalkSettings settings = short_walk(1.0);
  settings.control_period = 0.0015;
  const Evaluation e = walk(hsr_ix(), fig7_cpg(0.4), settings).evaluation;
  EXPECT_EQ(e.status, EvalStatus::invalid);
  EXPECT_THAT(e.reason, HasSubstr("whole number of physics steps"));
}

TEST_P(EveryEngine, TraceRecordsEveryControlPeriod) {
  WalkSettings settings = short_walk(1.0);
  settings.record_trace = true;
  const WalkResult r = walk(hsr_ix(), fig7_cpg(0.4), settings);
  // The settle (0.5 s) and the walk (1 s), one row per 1 ms control period.
  EXPECT_EQ(r.trace.size(), 1500u);
  EXPECT_NEAR(r.trace.front().t, -0.499, 1e-12);
  EXPECT_NEAR(r.trace.back().t, 1.0, 1e-12);
  double total = 0.0;
  for (const auto& foot : r.trace.back().pads) {
    for (double f : foot) total += f;
  }
  EXPECT_GT(total, 20.0);  // the FSRs carry the robot
}

}  // namespace
}  // namespace evocpg::sim

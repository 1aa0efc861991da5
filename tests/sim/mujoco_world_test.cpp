// What only the MuJoCo engine has: the MJCF it builds from the RobotModel, the faults MuJoCo
// itself reports, and its refusals. What both engines share is in world_test.cpp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "sim/leg_ik.hpp"
#include "sim/mujoco_compiled_model.hpp"
#include "sim/mujoco_model.hpp"
#include "sim/walk.hpp"
#include "sim/world.hpp"
#include "tests/sim/hsr_ix.hpp"

namespace evocpg::sim {
namespace {

using ::testing::HasSubstr;

WorldSettings mujoco() {
  WorldSettings settings;
  settings.engine = Engine::mujoco;
  return settings;
}

InitialState walking_ready() {
  InitialState initial;
  initial.joint_positions = walking_ready_pose(*hsr_ix(), 0.2395);
  return initial;
}

int count_elements(const std::string& xml, const std::string& tag) {
  int count = 0;
  const std::string opening = "<" + tag + " ";
  for (std::size_t at = xml.find(opening); at != std::string::npos;
       at = xml.find(opening, at + 1)) {
    ++count;
  }
  return count;
}

// A gait of small steps with the lengthened double support (u_z = 0.4).
cpg::CpgModelResult small_gait() {
  cpg::GaitParams gait;
  gait.ax = 0.015;
  gait.ay = 0.03;
  gait.az = 0.01;
  gait.uz = 0.4;
  return cpg::make_cpg_model(cpg::MatsuokaParams{}, gait);
}

// One body per URDF link, a free base, one joint and one servo per joint that moves and is not
// frozen, and the eight FSR pads by name.
TEST(MujocoModel, IsTheRobotModelsRobot) {
  const RobotModel& model = *hsr_ix();
  const std::vector<int> frozen = still_upper_body_joints(model);
  std::vector<std::optional<double>> locked(static_cast<std::size_t>(model.joint_count()));
  for (int j : frozen) locked[static_cast<std::size_t>(j)] = 0.0;
  int driven = 0;
  for (int j = 0; j < model.joint_count(); ++j) {
    if (model.joint(j).movable() && !locked[static_cast<std::size_t>(j)]) ++driven;
  }
  ASSERT_EQ(driven, 14);  // 12 leg joints and the two shoulder pitches

  const std::string xml = mujoco_model_xml(model, mujoco(), locked);
  EXPECT_EQ(count_elements(xml, "body"), model.link_count());
  EXPECT_EQ(count_elements(xml, "freejoint"), 1);
  EXPECT_EQ(count_elements(xml, "joint"), driven);
  EXPECT_EQ(count_elements(xml, "motor") + count_elements(xml, "velocity"), driven);
  for (Side side : kSides) {
    for (int pad = 0; pad < kPadCount; ++pad) {
      EXPECT_THAT(xml, HasSubstr("name=\"" + mujoco_pad_geom_name(model, side, pad) + "\""));
    }
  }
  EXPECT_EQ(mujoco_pad_geom_name(model, Side::right, 0), "r_foot/fsr_front_left");
}

// A non-finite force makes a bad acceleration, after which MuJoCo resets the state to the
// model's initial pose: a physical-looking state that is not the walk's, so it must be
// reported, not walked on.
TEST(MujocoWorld, ABadAccelerationIsDivergence) {
  const std::unique_ptr<World> world = make_world(hsr_ix(), mujoco(), walking_ready());
  world->step();
  EXPECT_FALSE(world->divergence());
  world->push_base(Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0));
  world->step();
  const std::optional<std::string> reason = world->divergence();
  ASSERT_TRUE(reason);
  EXPECT_THAT(*reason, HasSubstr("MuJoCo: bad acceleration"));
}

TEST(MujocoWorld, ABlowUpIsAWalkStatusNotACrash) {
  WalkSettings settings;
  settings.world = mujoco();
  settings.duration = 1.0;
  settings.pushes = {Push{0.2, std::numeric_limits<double>::infinity(), 0.1}};
  const cpg::CpgModelResult cpg = small_gait();
  ASSERT_TRUE(cpg.model);
  const Evaluation e = walk(hsr_ix(), *cpg.model, settings).evaluation;
  EXPECT_EQ(e.status, EvalStatus::physics_diverged);
  EXPECT_THAT(e.reason, HasSubstr("MuJoCo"));
}

// What the MuJoCo compiler refuses fails the world's construction with its message, and
// never reaches its default error handler (which ends the process).
TEST(MujocoWorld, SettingsMujocoRefusesThrowWithItsMessage) {
  WorldSettings settings = mujoco();
  settings.mujoco.condim = 2;
  try {
    make_world(hsr_ix(), settings, walking_ready());
    FAIL() << "condim 2 was accepted";
  } catch (const std::runtime_error& error) {
    EXPECT_THAT(error.what(), HasSubstr("MuJoCo"));
    EXPECT_THAT(error.what(), HasSubstr("condim"));
  }
}

// The engines differ in contact and servo models, not in the robot: standing still, both carry
// the robot's weight at the same height within a millimetre.
TEST(MujocoWorld, StandsWhereBulletStands) {
  const auto stand = [](const WorldSettings& settings) {
    const std::unique_ptr<World> world = make_world(hsr_ix(), settings, walking_ready());
    for (int i = 0; i < 2000; ++i) world->step();
    return world->base_state();
  };
  const BaseState bullet = stand(WorldSettings{});
  const BaseState mujoco_state = stand(mujoco());
  EXPECT_NEAR(mujoco_state.position.z(), bullet.position.z(), 1e-3);
  EXPECT_LT((mujoco_state.position - bullet.position).head<2>().norm(), 2e-3);
}

// One document, one compiled model, whichever World asks; another document, another model.
TEST(MujocoCompiledModel, OneDocumentIsCompiledOnceAndAnotherApart) {
  const RobotModel& model = *hsr_ix();
  const std::vector<std::optional<double>> unlocked(static_cast<std::size_t>(model.joint_count()));
  const std::string xml = mujoco_model_xml(model, mujoco(), unlocked);
  WorldSettings heavier_friction = mujoco();
  heavier_friction.ground_friction *= 2.0;
  const std::string other = mujoco_model_xml(model, heavier_friction, unlocked);
  ASSERT_NE(xml, other);
  const auto first = compiled_mujoco_model(xml);
  EXPECT_EQ(compiled_mujoco_model(xml), first);
  EXPECT_NE(compiled_mujoco_model(other), first);
  forget_compiled_mujoco_models();
  EXPECT_NE(compiled_mujoco_model(xml), first);
}

// A walk on a model compiled before for another walk is the walk on a model compiled for it,
// to the last bit: the shared model is only read while the walks step it.
TEST(MujocoCompiledModel, AWalkOnASharedModelIsTheWalkOnItsOwn) {
  WalkSettings settings;
  settings.world = mujoco();
  settings.duration = 1.0;
  settings.record_trace = true;
  const cpg::CpgModelResult cpg = small_gait();
  ASSERT_TRUE(cpg.model);
  forget_compiled_mujoco_models();
  const WalkResult own = walk(hsr_ix(), *cpg.model, settings);
  const WalkResult shared = walk(hsr_ix(), *cpg.model, settings);
  EXPECT_EQ(shared.evaluation.fitness, own.evaluation.fitness);
  ASSERT_EQ(shared.trace.size(), own.trace.size());
  for (std::size_t i = 0; i < own.trace.size(); ++i) {
    ASSERT_EQ(shared.trace[i].pelvis, own.trace[i].pelvis) << "sample " << i;
    ASSERT_EQ(shared.trace[i].pitch, own.trace[i].pitch) << "sample " << i;
  }
}

}  // namespace
}  // namespace evocpg::sim

#include "sim/world.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include "core/eval/random.hpp"
#include "sim/leg_ik.hpp"
#include "sim/walk.hpp"
#include "tests/sim/hsr_ix.hpp"

namespace evocpg::sim {
namespace {

using ::testing::HasSubstr;

constexpr double kZc = 0.2395;
constexpr double kGravity = 9.81;

WorldSettings in_engine(Engine engine, WorldSettings settings = {}) {
  settings.engine = engine;
  return settings;
}

InitialState walking_ready() {
  InitialState initial;
  initial.joint_positions = walking_ready_pose(*hsr_ix(), kZc);
  return initial;
}

double total_force(const PadForces& forces) {
  double sum = 0.0;
  for (const auto& foot : forces) {
    for (double force : foot) sum += force;
  }
  return sum;
}

double foot_force(const PadForces& forces, Side side) {
  double sum = 0.0;
  for (double force : forces[static_cast<std::size_t>(side)]) sum += force;
  return sum;
}

// Steps `seconds` of simulated time, failing the test at the first diverged state.
void run(World& world, double seconds) {
  const auto steps = static_cast<int>(std::lround(seconds / world.settings().time_step));
  for (int i = 0; i < steps; ++i) {
    world.step();
    const std::optional<std::string> reason = world.divergence();
    ASSERT_FALSE(reason) << "t = " << world.time() << ": " << *reason;
  }
}

struct StandingResult {
  BaseState start;
  BaseState end;
  PadForces mean_forces{};
};

// Holds the walking-ready pose for 3 s and averages the pad forces over the last second.
StandingResult stand_for_3s(const WorldSettings& settings) {
  const std::unique_ptr<World> built = make_world(hsr_ix(), settings, walking_ready());
  World& world = *built;
  StandingResult result;
  result.start = world.base_state();
  run(world, 2.0);
  const int averaged_steps = 1000;
  for (int i = 0; i < averaged_steps; ++i) {
    world.step();
    for (std::size_t s = 0; s < 2; ++s) {
      for (std::size_t p = 0; p < kPadCount; ++p) {
        result.mean_forces[s][p] += world.pad_forces()[s][p] / averaged_steps;
      }
    }
  }
  EXPECT_FALSE(world.divergence());
  result.end = world.base_state();
  return result;
}

void expect_stood_still(const StandingResult& result) {
  EXPECT_NEAR(result.end.position.z(), result.start.position.z(), 0.003);
  EXPECT_LT((result.end.position - result.start.position).head<2>().norm(), 0.005);
  EXPECT_LT(std::abs(result.end.roll), 0.01);
  EXPECT_LT(std::abs(result.end.pitch), 0.01);
  EXPECT_LT(std::abs(result.end.yaw), 0.01);
}

// What both engines must do alike: everything the walk, the IK and f2 rely on.
class EveryEngine : public ::testing::TestWithParam<Engine> {
 protected:
  WorldSettings settings() const { return in_engine(GetParam()); }
  std::unique_ptr<World> build(const WorldSettings& settings, const InitialState& initial) const {
    return make_world(hsr_ix(), in_engine(GetParam(), settings), initial);
  }
  std::unique_ptr<World> build(const InitialState& initial = walking_ready()) const {
    return build(WorldSettings{}, initial);
  }
};

INSTANTIATE_TEST_SUITE_P(World, EveryEngine, ::testing::Values(Engine::bullet, Engine::mujoco),
                         [](const ::testing::TestParamInfo<Engine>& info) {
                           return info.param == Engine::bullet ? "Bullet" : "Mujoco";
                         });

TEST_P(EveryEngine, StartsWithTheSolesOnTheGround) {
  const std::unique_ptr<World> built = build();
  World& world = *built;
  const BaseState base = world.base_state();
  EXPECT_NEAR(base.position.z(), kZc + 0.030 + 1e-4, 1e-12);
  EXPECT_TRUE(base.orientation.toRotationMatrix().isIdentity(1e-12));
  const std::vector<double> expected = walking_ready_pose(*hsr_ix(), kZc);
  const std::vector<double> positions = world.joint_positions();
  for (std::size_t j = 0; j < positions.size(); ++j) EXPECT_DOUBLE_EQ(positions[j], expected[j]);
  EXPECT_DOUBLE_EQ(total_force(world.pad_forces()), 0.0);
}

// The multibody's COM-centred link frames, mapped back, must give the URDF's kinematics.
void expect_link_poses_match_the_model(const std::shared_ptr<const RobotModel>& model,
                                       Engine engine) {
  Rng rng(3);
  InitialState initial;
  for (const Joint& joint : model->joints()) {
    initial.joint_positions.push_back(rng.uniform(joint.lower, joint.upper));
  }
  initial.base_xy = Eigen::Vector2d(0.3, -0.2);
  initial.base_yaw = 0.7;
  const std::unique_ptr<const World> built = make_world(model, in_engine(engine), initial);
  const World& world = *built;
  const Eigen::Isometry3d pelvis = world.link_pose(0);
  EXPECT_NEAR(pelvis.translation().x(), 0.3, 1e-12);
  EXPECT_NEAR(world.base_state().yaw, 0.7, 1e-12);
  const std::vector<Eigen::Isometry3d> expected = link_poses(*model, initial.joint_positions);
  for (int l = 0; l < model->link_count(); ++l) {
    const Eigen::Isometry3d actual = pelvis.inverse() * world.link_pose(l);
    EXPECT_LT((actual.translation() - expected[static_cast<std::size_t>(l)].translation()).norm(),
              1e-12)
        << model->link(l).name;
    EXPECT_LT((actual.linear() - expected[static_cast<std::size_t>(l)].linear()).norm(), 1e-12)
        << model->link(l).name;
  }
}

TEST_P(EveryEngine, LinkPosesMatchTheModel) {
  expect_link_poses_match_the_model(hsr_ix(), GetParam());
}

TEST_P(EveryEngine, LinkPosesMatchTheModelWithRotatedInertia) {
  std::ifstream in(std::filesystem::path(EVOCPG_SOURCE_DIR) / "sim/models/hsr_ix.urdf");
  std::ostringstream text;
  text << in.rdbuf();
  std::string urdf = text.str();
  // A thigh whose inertial frame is offset, tilted and carries products of inertia: its COM
  // frame (on principal axes) is then neither at nor parallel to the link frame.
  const std::string from =
      "<origin xyz=\"0 0 -0.0625\" rpy=\"0 0 0\"/>\n      <mass value=\"0.3\"/>\n      "
      "<inertia ixx=\"3.381250e-04\" ixy=\"0\" ixz=\"0\"";
  const std::size_t at = urdf.find(from, urdf.find("<link name=\"l_thigh\">"));
  ASSERT_NE(at, std::string::npos);
  urdf.replace(at, from.size(),
               "<origin xyz=\"0.004 -0.002 -0.06\" rpy=\"0.3 -0.2 0.5\"/>\n      <mass "
               "value=\"0.3\"/>\n      <inertia ixx=\"3.381250e-04\" ixy=\"2e-5\" "
               "ixz=\"-1e-5\"");
  expect_link_poses_match_the_model(
      std::make_shared<const RobotModel>(RobotModel::from_string(urdf)), GetParam());
}

TEST_P(EveryEngine, StandsThreeSecondsWithEvenPadForces) {
  const StandingResult result = stand_for_3s(settings());
  expect_stood_still(result);

  const double weight = hsr_ix()->total_mass() * kGravity;
  EXPECT_NEAR(total_force(result.mean_forces), weight, 0.02 * weight);
  EXPECT_NEAR(foot_force(result.mean_forces, Side::left), weight / 2, 0.05 * weight);
  EXPECT_NEAR(foot_force(result.mean_forces, Side::right), weight / 2, 0.05 * weight);
  // Soft pads share the load: every pad carries a fair part of its eighth.
  for (const auto& foot : result.mean_forces) {
    for (double force : foot) {
      EXPECT_GT(force, 0.4 * weight / 8);
      EXPECT_LT(force, 2.0 * weight / 8);
    }
  }
}

TEST(World, StandsOnRigidPadsToo) {
  WorldSettings settings;
  settings.bullet.foot_contact.reset();
  const StandingResult result = stand_for_3s(settings);
  expect_stood_still(result);
  const double weight = hsr_ix()->total_mass() * kGravity;
  EXPECT_NEAR(total_force(result.mean_forces), weight, 0.02 * weight);
}

TEST_P(EveryEngine, StandsWithTheUpperBodyFrozen) {
  const RobotModel& model = *hsr_ix();
  WorldSettings settings = this->settings();
  settings.frozen_joints = still_upper_body_joints(model);
  ASSERT_EQ(settings.frozen_joints.size(), 12u);
  InitialState initial = walking_ready();
  const int elbow = model.joint_index("l_elbow_pitch");
  initial.joint_positions[static_cast<std::size_t>(elbow)] = -0.5;

  const std::unique_ptr<World> built = build(settings, initial);
  World& world = *built;
  world.set_joint_target(elbow, 0.0);  // ignored: the elbow is locked
  run(world, 1.0);
  EXPECT_DOUBLE_EQ(world.joint_position(elbow), -0.5);
  EXPECT_DOUBLE_EQ(world.joint_velocity(elbow), 0.0);
  const double weight = model.total_mass() * kGravity;
  EXPECT_NEAR(total_force(world.filtered_pad_forces()), weight, 0.03 * weight);
  EXPECT_LT(std::abs(world.base_state().pitch), 0.02);
}

double largest_link_offset(const World& a, const World& b) {
  double largest = 0.0;
  for (int l = 0; l < a.model().link_count(); ++l) {
    const Eigen::Isometry3d pa = a.link_pose(l);
    const Eigen::Isometry3d pb = b.link_pose(l);
    largest = std::max({largest, (pa.translation() - pb.translation()).norm(),
                        (pa.linear() - pb.linear()).cwiseAbs().maxCoeff()});
  }
  return largest;
}

// Merging is a change of how the same rigid bodies are built, not of the robot: every link
// starts where it did, every joint reads what it did, and the standing robot stays put on
// the same weight.
TEST(World, MergedRigidLinksAreTheSameRobot) {
  const RobotModel& model = *hsr_ix();
  WorldSettings separate;
  separate.frozen_joints = still_upper_body_joints(model);
  WorldSettings merged = separate;
  merged.bullet.merge_rigid_links = true;
  InitialState initial = walking_ready();
  const int elbow = model.joint_index("l_elbow_pitch");
  const int shoulder = model.joint_index("l_shoulder_pitch");
  initial.joint_positions[static_cast<std::size_t>(elbow)] = -0.5;
  initial.joint_positions[static_cast<std::size_t>(shoulder)] = 0.3;

  const std::unique_ptr<World> built_a = make_world(hsr_ix(), separate, initial);
  const std::unique_ptr<World> built_b = make_world(hsr_ix(), merged, initial);
  World& a = *built_a;
  World& b = *built_b;
  EXPECT_LT(largest_link_offset(a, b), 1e-12);
  EXPECT_EQ(a.joint_positions(), b.joint_positions());
  EXPECT_NEAR((a.base_state().position - b.base_state().position).norm(), 0.0, 1e-12);

  run(a, 1.0);
  run(b, 1.0);
  EXPECT_LT(largest_link_offset(a, b), 2e-3);
  EXPECT_DOUBLE_EQ(b.joint_position(elbow), -0.5);
  EXPECT_DOUBLE_EQ(b.joint_velocity(elbow), 0.0);
  EXPECT_NEAR(b.joint_position(shoulder), a.joint_position(shoulder), 1e-3);
  const double weight = model.total_mass() * kGravity;
  EXPECT_NEAR(total_force(b.filtered_pad_forces()), weight, 0.03 * weight);
  EXPECT_LT(std::abs(b.base_state().pitch), 0.02);
}

// Knocked over, the robot comes to rest on its body; without body contact only the feet
// touch the ground, and the body sinks through it.
TEST_P(EveryEngine, WithoutBodyContactOnlyTheFeetMeetTheGround) {
  const auto lowest_pelvis = [this](bool body_contact) {
    WorldSettings settings = this->settings();
    settings.body_contact = body_contact;
    const std::unique_ptr<World> built = build(settings, walking_ready());
    World& world = *built;
    double lowest = world.base_state().position.z();
    for (int i = 0; i < 2000; ++i) {
      if (i < 100) world.push_base(Eigen::Vector3d(0.0, 60.0, 0.0));
      world.step();
      lowest = std::min(lowest, world.base_state().position.z());
    }
    EXPECT_FALSE(world.divergence());
    return lowest;
  };
  // The pelvis centre comes to rest about 10 cm up with body contact, and sinks 28 cm below
  // the ground without.
  EXPECT_GT(lowest_pelvis(true), 0.0);
  EXPECT_LT(lowest_pelvis(false), -0.02);
}

// The two solver options reach Bullet: each changes the steps, and the robot still stands.
TEST(World, SolverOptionsChangeTheStepsAndTheRobotStillStands) {
  WorldSettings warm;
  warm.bullet.articulated_warmstarting = true;
  WorldSettings two_rows;
  two_rows.bullet.implicit_cone_friction = false;
  const StandingResult base = stand_for_3s(WorldSettings{});
  for (const WorldSettings& settings : {warm, two_rows}) {
    const StandingResult result = stand_for_3s(settings);
    expect_stood_still(result);
    EXPECT_NE(result.end.position, base.end.position);
  }
}

TEST_P(EveryEngine, ServosTrackTargetsWithinLimits) {
  const RobotModel& model = *hsr_ix();
  const std::unique_ptr<World> built = build();
  World& world = *built;
  const int shoulder = model.joint_index("r_shoulder_pitch");
  const int elbow = model.joint_index("r_elbow_pitch");
  world.set_joint_target(shoulder, -0.6);
  world.set_joint_target(elbow, -5.0);  // beyond the -2.4 limit
  double fastest_shoulder = 0.0;
  for (int i = 0; i < 1000; ++i) {
    world.step();
    fastest_shoulder = std::max(fastest_shoulder, std::abs(world.joint_velocity(shoulder)));
  }
  // The servo asks for 20/s x 0.6 rad = 12 rad/s at first; the URDF caps it at 6 rad/s.
  EXPECT_GT(fastest_shoulder, 0.9 * model.joint(shoulder).velocity);
  EXPECT_LT(fastest_shoulder, 1.05 * model.joint(shoulder).velocity);
  EXPECT_NEAR(world.joint_position(shoulder), -0.6, 0.01);
  EXPECT_NEAR(world.joint_position(elbow), model.joint(elbow).lower, 0.01);
  EXPECT_THROW(world.set_joint_target(shoulder, std::nan("")), std::invalid_argument);
}

// Every servo must move its own joint: a constraint whose links both lack a collider is in no
// simulation island and Bullet never solves it (the hip roll joints sit between two
// geometry-less housings). In free fall nothing but the servo moves a joint.
TEST_P(EveryEngine, EveryServoDrivesItsJointInFreeFall) {
  const RobotModel& model = *hsr_ix();
  for (int j = 0; j < model.joint_count(); ++j) {
    const Joint& joint = model.joint(j);
    if (!joint.movable()) continue;
    InitialState initial = walking_ready();
    initial.ground_clearance = 2.0;
    const std::unique_ptr<World> built = build(initial);
    World& world = *built;
    const double start = initial.joint_positions[static_cast<std::size_t>(j)];
    const double target = std::clamp(start + 0.2, joint.lower, joint.upper);
    world.set_joint_target(j, target);
    for (int i = 0; i < 200; ++i) world.step();
    EXPECT_NEAR(world.joint_position(j), target, 0.02) << joint.name;
  }
}

TEST_P(EveryEngine, PadsReadZeroInTheAirAndTheWeightAfterLanding) {
  InitialState initial = walking_ready();
  initial.ground_clearance = 0.05;
  const std::unique_ptr<World> built = build(initial);
  World& world = *built;
  run(world, 0.05);  // free fall of 1.2 cm: still in the air
  EXPECT_DOUBLE_EQ(total_force(world.pad_forces()), 0.0);
  run(world, 1.5);
  const double weight = hsr_ix()->total_mass() * kGravity;
  EXPECT_NEAR(total_force(world.filtered_pad_forces()), weight, 0.03 * weight);
}

// Sinusoidal targets on legs and arms so that contacts, motors and limits all take part.
std::vector<double> targets_at(const std::vector<double>& base_pose, int step, double amplitude) {
  std::vector<double> targets = base_pose;
  const double phase = 2.0 * 3.141592653589793 * step / 700.0;
  const RobotModel& model = *hsr_ix();
  targets[static_cast<std::size_t>(model.joint_index("l_shoulder_pitch"))] +=
      amplitude * std::sin(phase);
  targets[static_cast<std::size_t>(model.joint_index("r_shoulder_pitch"))] -=
      amplitude * std::sin(phase);
  targets[static_cast<std::size_t>(model.joint_index("l_hip_roll"))] +=
      0.2 * amplitude * std::sin(phase);
  targets[static_cast<std::size_t>(model.joint_index("r_hip_roll"))] +=
      0.2 * amplitude * std::sin(phase);
  targets[static_cast<std::size_t>(model.joint_index("l_ankle_roll"))] -=
      0.2 * amplitude * std::sin(phase);
  targets[static_cast<std::size_t>(model.joint_index("r_ankle_roll"))] -=
      0.2 * amplitude * std::sin(phase);
  return targets;
}

struct Snapshot {
  std::array<double, 13> base{};
  std::vector<double> joints;
};

Snapshot run_scripted(Engine engine, double amplitude) {
  const InitialState initial = walking_ready();
  const std::unique_ptr<World> built = make_world(hsr_ix(), in_engine(engine), initial);
  World& world = *built;
  for (int step = 0; step < 2000; ++step) {
    world.set_joint_targets(targets_at(initial.joint_positions, step, amplitude));
    world.step();
  }
  const BaseState base = world.base_state();
  Snapshot snapshot;
  snapshot.base = {base.position.x(),        base.position.y(),         base.position.z(),
                   base.orientation.w(),     base.orientation.x(),      base.orientation.y(),
                   base.orientation.z(),     base.linear_velocity.x(),  base.linear_velocity.y(),
                   base.linear_velocity.z(), base.angular_velocity.x(), base.angular_velocity.y(),
                   base.angular_velocity.z()};
  snapshot.joints = world.joint_positions();
  EXPECT_FALSE(world.divergence());
  return snapshot;
}

TEST_P(EveryEngine, FreshWorldsAreBitIdentical) {
  const Snapshot first = run_scripted(GetParam(), 0.5);
  const Snapshot second = run_scripted(GetParam(), 0.5);
  EXPECT_EQ(std::memcmp(first.base.data(), second.base.data(), sizeof(first.base)), 0);
  ASSERT_EQ(first.joints.size(), second.joints.size());
  EXPECT_EQ(
      std::memcmp(first.joints.data(), second.joints.data(), first.joints.size() * sizeof(double)),
      0);
  // The comparison can tell runs apart: other targets give another state.
  const Snapshot other = run_scripted(GetParam(), 0.4);
  EXPECT_NE(std::memcmp(first.base.data(), other.base.data(), sizeof(first.base)), 0);
}

// Rollouts run in parallel during evolution; an engine must keep no shared state that couples
// concurrent worlds.
TEST_P(EveryEngine, ConcurrentWorldsMatchASerialRun) {
  const Engine engine = GetParam();
  const Snapshot serial = run_scripted(engine, 0.5);
  std::array<Snapshot, 2> in_threads;
  std::thread first([&] { in_threads[0] = run_scripted(engine, 0.5); });
  std::thread second([&] { in_threads[1] = run_scripted(engine, 0.5); });
  first.join();
  second.join();
  for (const Snapshot& snapshot : in_threads) {
    EXPECT_EQ(std::memcmp(serial.base.data(), snapshot.base.data(), sizeof(serial.base)), 0);
    EXPECT_EQ(std::memcmp(serial.joints.data(), snapshot.joints.data(),
                          serial.joints.size() * sizeof(double)),
              0);
  }
}

TEST_P(EveryEngine, DivergenceNamesTheReason) {
  WorldSettings settings = this->settings();
  EXPECT_FALSE(build(settings, walking_ready())->divergence());

  settings.divergence.max_base_speed = 0.5;
  InitialState dropped = walking_ready();
  dropped.ground_clearance = 1.0;
  const std::unique_ptr<World> falling = build(settings, dropped);
  for (int i = 0; i < 100; ++i) falling->step();  // 0.1 s of free fall: about 1 m/s
  const std::optional<std::string> reason = falling->divergence();
  ASSERT_TRUE(reason);
  EXPECT_THAT(*reason, HasSubstr("base speed"));

  WorldSettings sunk = this->settings();
  sunk.divergence.min_base_height = 0.5;
  const std::optional<std::string> below = build(sunk, walking_ready())->divergence();
  ASSERT_TRUE(below);
  EXPECT_THAT(*below, HasSubstr("below the ground"));
}

TEST_P(EveryEngine, RejectsInconsistentArguments) {
  InitialState short_pose;
  short_pose.joint_positions = {0.0};
  EXPECT_THROW(build(short_pose), std::invalid_argument);
  WorldSettings no_steps = settings();
  no_steps.time_step = 0.0;
  EXPECT_THROW(build(no_steps, walking_ready()), std::invalid_argument);
  EXPECT_THROW(make_world(nullptr, settings(), walking_ready()), std::invalid_argument);
  // Refused before the engine builds anything, by the part of World both engines share.
  WorldSettings bad_frozen = settings();
  bad_frozen.frozen_joints = {99};
  EXPECT_THROW(build(bad_frozen, walking_ready()), std::out_of_range);
}

}  // namespace
}  // namespace evocpg::sim

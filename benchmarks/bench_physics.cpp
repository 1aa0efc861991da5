// Physics throughput of one World at 1 kHz on one core.
//
//   evocpg_sim_bench [--benchmark_filter=...]
//
// Arguments of BM_Step: the engine (0 Bullet, 1 MuJoCo), solver iterations (Bullet only),
// whether the upper-body joints other than the shoulder pitches are frozen (1) or motorised
// (0), and whether the pads are soft (1) or rigid (0; Bullet only). The robot holds the
// walking-ready pose while its arms swing and its hips sway, so motors, limits and the eight pad
// contacts are all active.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>

#include "sim/leg_ik.hpp"
#include "sim/walk.hpp"
#include "sim/world.hpp"

namespace evocpg::sim {
namespace {

std::shared_ptr<const RobotModel> hsr_ix() {
  static const auto model = std::make_shared<const RobotModel>(
      RobotModel::from_file(std::filesystem::path(EVOCPG_SOURCE_DIR) / "sim/models/hsr_ix.urdf"));
  return model;
}

void BM_Step(benchmark::State& state) {
  const RobotModel& model = *hsr_ix();
  WorldSettings settings;
  settings.engine = state.range(0) == 0 ? Engine::bullet : Engine::mujoco;
  settings.bullet.iterations = static_cast<int>(state.range(1));
  if (state.range(2) != 0) settings.frozen_joints = still_upper_body_joints(model);
  if (state.range(3) == 0) settings.bullet.foot_contact.reset();
  InitialState initial;
  initial.joint_positions = walking_ready_pose(model, 0.2395);

  const std::unique_ptr<World> built = make_world(hsr_ix(), settings, initial);
  World& world = *built;
  const int l_shoulder = model.joint_index("l_shoulder_pitch");
  const int r_shoulder = model.joint_index("r_shoulder_pitch");
  const int l_hip_roll = model.joint_index("l_hip_roll");
  const int r_hip_roll = model.joint_index("r_hip_roll");
  const double dt = settings.time_step;
  for (int i = 0; i < 200; ++i) world.step();  // settle onto the pads

  std::int64_t steps = 0;
  for (auto _ : state) {
    const double swing = std::sin(2.0 * std::numbers::pi * world.time() / 1.48);
    world.set_joint_target(l_shoulder, 0.4 * swing);
    world.set_joint_target(r_shoulder, -0.4 * swing);
    world.set_joint_target(l_hip_roll, 0.05 * swing);
    world.set_joint_target(r_hip_roll, 0.05 * swing);
    world.step();
    ++steps;
  }
  if (world.divergence()) state.SkipWithError(world.divergence()->c_str());
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["realtime_x"] =
      benchmark::Counter(static_cast<double>(steps) * dt, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Step)
    ->ArgNames({"engine", "iterations", "frozen", "soft"})
    ->ArgsProduct({{0}, {10, 20, 50}, {0, 1}, {1}})
    ->Args({0, 20, 0, 0})
    ->Args({0, 20, 1, 0})
    ->ArgsProduct({{1}, {20}, {0, 1}, {1}})
    ->Unit(benchmark::kMicrosecond);

// Cost of building a fresh world, paid once per rollout (for MuJoCo: generating the MJCF,
// compiling it and making the simulation data). Argument: the engine (0 Bullet, 1 MuJoCo).
void BM_BuildWorld(benchmark::State& state) {
  InitialState initial;
  initial.joint_positions = walking_ready_pose(*hsr_ix(), 0.2395);
  WorldSettings settings;
  settings.engine = state.range(0) == 0 ? Engine::bullet : Engine::mujoco;
  settings.frozen_joints = still_upper_body_joints(*hsr_ix());
  for (auto _ : state) {
    const std::unique_ptr<World> world = make_world(hsr_ix(), settings, initial);
    benchmark::DoNotOptimize(world->time());
  }
}
BENCHMARK(BM_BuildWorld)->ArgName("engine")->DenseRange(0, 1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace evocpg::sim

BENCHMARK_MAIN();

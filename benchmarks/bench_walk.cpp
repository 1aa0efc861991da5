// Simulated seconds per CPU second of the Fig. 7 walk on one core, at the default physics
// settings, at the settings before the solver and model speed-ups, with each speed-up alone,
// and in MuJoCo. CPU time, not wall time, so a loaded machine does not read as a slow walk; compare
// the settings interleaved and as medians:
//   build/benchmarks/evocpg_bench --benchmark_filter=Walk --benchmark_repetitions=5
//     --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <array>
#include <ctime>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "objectives/f2_objective.hpp"
#include "run/evocpg_schema.hpp"
#include "sim/mujoco_compiled_model.hpp"

namespace {

struct PhysicsSetting {
  const char* name;
  std::vector<std::string> overrides;
};

// The four speed-ups the defaults combine, each reverted by one override.
const std::vector<std::string> kBeforeSpeedUps = {
    "sim.iterations=50", "sim.articulated_warmstarting=false", "sim.implicit_cone_friction=true",
    "sim.merge_rigid_links=false", "sim.body_contact=true"};

std::vector<std::string> before_plus(std::vector<std::string> extra) {
  std::vector<std::string> overrides = kBeforeSpeedUps;
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return overrides;
}

const std::array<PhysicsSetting, 10> kSettings = {{
    {"default", {}},
    {"before", kBeforeSpeedUps},
    {"before+warmstart20", before_plus({"sim.articulated_warmstarting=true", "sim.iterations=20"})},
    {"before+two_friction_rows", before_plus({"sim.implicit_cone_friction=false"})},
    {"before+merged_links", before_plus({"sim.merge_rigid_links=true"})},
    {"before+feet_only_contact", before_plus({"sim.body_contact=false"})},
    {"default_2ms_40", {"sim.dt=0.002", "cpg.dt=0.002", "sim.iterations=40"}},
    {"default_rigid_pads", {"sim.soft_contact=false"}},
    // The second engine at its defaults, and with the integrator it was first tried with.
    {"mujoco", {"sim.engine=mujoco"}},
    {"mujoco_implicit", {"sim.engine=mujoco", "mujoco.integrator=implicit"}},
}};

double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// One 10 s walk of configs/paper/fig7-uz04.yaml per iteration at setting range(0).
void BM_Fig7Walk(benchmark::State& state) {
  const PhysicsSetting& setting = kSettings.at(static_cast<std::size_t>(state.range(0)));
  std::vector<std::string> overrides = {"walk.duration=10"};
  overrides.insert(overrides.end(), setting.overrides.begin(), setting.overrides.end());
  const auto config = evocpg::config::Config::load(
      EVOCPG_SOURCE_DIR "/configs/paper/fig7-uz04.yaml", overrides, evocpg::evocpg_schema());
  const evocpg::F2Objective objective(config);
  const double dt = config.real("sim.dt");
  double simulated = 0.0, cpu = 0.0, wall = 0.0, physics = 0.0, fell = 0.0;
  for (auto _ : state) {
    const double start = thread_cpu_seconds();
    const evocpg::Evaluation e = objective.walk(false).evaluation;
    cpu += thread_cpu_seconds() - start;
    simulated += e.metrics.at("sim_time") + config.real("walk.settle");
    wall += e.metrics.at("wall_time");
    physics += e.metrics.at("wall_time_physics");
    fell += e.metrics.at("fell");
  }
  const double steps = simulated / dt;
  state.SetLabel(setting.name);
  state.counters["realtime_factor_cpu"] = simulated / cpu;
  state.counters["steps_per_cpu_s"] = steps / cpu;
  state.counters["cpu_us_per_step"] = cpu / steps * 1e6;
  state.counters["physics_share"] = physics / wall;
  state.counters["fell"] = fell / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Fig7Walk)
    ->ArgName("setting")
    ->DenseRange(0, static_cast<int>(kSettings.size()) - 1)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

// A MuJoCo walk of range(0) seconds per iteration, its model compiled for it (range(1) = 0,
// as every walk did before compiled models were shared) or shared with the walks before it
// (1). CPU time per walk; compare interleaved:
//   build/benchmarks/evocpg_bench --benchmark_filter=MujocoWalk --benchmark_repetitions=9
//     --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
void BM_MujocoWalk(benchmark::State& state) {
  const auto config = evocpg::config::Config::load(
      EVOCPG_SOURCE_DIR "/configs/paper/fig7-uz04.yaml",
      {"sim.engine=mujoco", "walk.duration=" + std::to_string(state.range(0))},
      evocpg::evocpg_schema());
  const evocpg::F2Objective objective(config);
  const bool shared = state.range(1) != 0;
  objective.walk(false);  // the shared model, compiled before the first timed walk
  double cpu = 0.0;
  for (auto _ : state) {
    if (!shared) evocpg::sim::forget_compiled_mujoco_models();
    const double start = thread_cpu_seconds();
    benchmark::DoNotOptimize(objective.walk(false).evaluation.fitness);
    cpu += thread_cpu_seconds() - start;
  }
  state.SetLabel(shared ? "shared model" : "compiled per walk");
  state.counters["cpu_ms_per_walk"] = 1e3 * cpu / static_cast<double>(state.iterations());
}
BENCHMARK(BM_MujocoWalk)
    ->ArgNames({"seconds", "shared"})
    ->ArgsProduct({{1, 10}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

}  // namespace

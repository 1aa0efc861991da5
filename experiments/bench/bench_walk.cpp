// Simulated seconds per wall second of the Fig. 7 walk on one core, split into physics
// (Bullet) and controller (CPG, gait, leg IK, FSR feedback). Run:
//   build/experiments/bench/evocpg_bench --benchmark_filter=Walk
#include <benchmark/benchmark.h>

#include <string>

#include "core/config/config.hpp"
#include "experiments/f2_objective.hpp"

namespace {

// One 10 s walk of configs/paper/fig7-uz04.yaml per iteration, at the given solver
// iterations (range 0), physics step in microseconds (range 1) and contact model (range 2:
// 1 soft, 0 rigid).
void BM_Fig7Walk(benchmark::State& state) {
  const double dt = static_cast<double>(state.range(1)) * 1e-6;
  const auto config = evocpg::config::Config::load(
      EVOCPG_SOURCE_DIR "/configs/paper/fig7-uz04.yaml",
      {"walk.duration=10", "sim.iterations=" + std::to_string(state.range(0)),
       "sim.dt=" + std::to_string(dt), "cpg.dt=" + std::to_string(dt),
       std::string("sim.soft_contact=") + (state.range(2) ? "true" : "false")});
  const evocpg::F2Objective objective(config, {});
  double simulated = 0.0, wall = 0.0, physics = 0.0, fell = 0.0;
  for (auto _ : state) {
    const evocpg::Evaluation e = objective.walk(config, false).evaluation;
    simulated += e.metrics.at("sim_time") + config.real("walk.settle");
    wall += e.metrics.at("wall_time");
    physics += e.metrics.at("wall_time_physics");
    fell += e.metrics.at("fell");
  }
  state.counters["realtime_factor"] = simulated / wall;
  state.counters["physics_share"] = physics / wall;
  state.counters["controller_us_per_step"] = (wall - physics) / (simulated / dt) * 1e6;
  state.counters["fell"] = fell / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Fig7Walk)
    ->ArgNames({"iterations", "dt_us", "soft"})
    ->Args({50, 1000, 1})
    ->Args({20, 1000, 1})
    ->Args({100, 1000, 1})
    ->Args({50, 1000, 0})
    ->Args({50, 2000, 1})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace

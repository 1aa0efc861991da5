// What the run store costs: one generation committed (its evaluations and the optimiser
// state) per iteration, for the Fig. 8 process's shape (20 walks of 5 gains, f2's metrics),
// and the store's size per 1000 evaluations.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "core/config/config.hpp"
#include "core/store/sqlite_run_store.hpp"
#include "core/store/store_schema.hpp"
#include "objectives/problem.hpp"
#include "optimizers/optimizer_registry.hpp"
#include "run/evocpg_schema.hpp"

namespace {

namespace fs = std::filesystem;

// A generation as the run loop records it, with a real QEA state after it.
evocpg::store::GenerationRecord fig8_generation(int number, evocpg::Optimizer& optimizer) {
  evocpg::store::GenerationRecord record;
  record.generation = number;
  const auto& batch = optimizer.ask();
  std::vector<double> fitness;
  for (const auto& candidate : batch) {
    evocpg::store::EvaluationRecord e;
    e.generation = number;
    e.index = candidate.index;
    e.values = candidate.values;
    e.bits.assign(candidate.bits.size(), '0');
    e.result.evaluation.fitness = 0.3 + 1e-3 * static_cast<double>(candidate.index);
    for (const char* metric :
         {"fell", "time_walked", "sim_time", "distance_forward", "distance_commanded",
          "distance_lateral", "heading_drift", "ds_fraction", "f_p", "f_r", "pitch_abs_mean",
          "roll_abs_mean", "ik_clamped", "wall_time", "wall_time_physics"}) {
      e.result.evaluation.metrics[metric] = 0.123456789012345 * static_cast<double>(e.index + 1);
    }
    e.result.worker = "host-12345-abcdef";
    e.result.wall_time_s = 2.9;
    fitness.push_back(e.result.evaluation.fitness);
    record.evaluations.push_back(std::move(e));
  }
  optimizer.tell(fitness);
  record.best_fitness = optimizer.best().fitness;
  record.best_values = optimizer.best().values;
  record.optimizer_state = optimizer.save();
  return record;
}

void BM_CommitFig8Generation(benchmark::State& state) {
  const auto config =
      evocpg::config::Config::load(std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/fig8.yaml",
                                   {"qea.generations=100000"}, evocpg::evocpg_schema());
  const evocpg::Problem problem = evocpg::make_problem(config);
  const auto optimizer = evocpg::make_optimizer(config, problem);
  const fs::path dir = fs::temp_directory_path() / "evocpg-bench-store";
  fs::remove_all(dir);
  std::size_t evaluations = 0;
  {
    auto store = evocpg::store::SqliteRunStore::create(dir);
    store->begin(config);
    evocpg::store::RunSummary summary;
    summary.status = "running";
    int number = 0;
    for (auto _ : state) {
      state.PauseTiming();
      const auto record = fig8_generation(number++, *optimizer);
      evaluations += record.evaluations.size();
      state.ResumeTiming();
      store->commit(record, summary);
    }
  }
  const double bytes = static_cast<double>(fs::file_size(evocpg::store::store_file(dir)));
  state.counters["evaluations_per_commit"] =
      static_cast<double>(evaluations) / static_cast<double>(state.iterations());
  state.counters["store_bytes_per_1000_evaluations"] =
      bytes * 1000.0 / static_cast<double>(evaluations);
  fs::remove_all(dir);
}
BENCHMARK(BM_CommitFig8Generation)->Unit(benchmark::kMillisecond)->Iterations(500);

}  // namespace

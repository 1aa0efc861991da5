// Throughput of the f1 objective (eq 23) and of the optimiser around it. Run:
//   build/benchmarks/evocpg_bench --benchmark_filter=F1
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/eval/local_evaluator.hpp"
#include "objectives/problem.hpp"
#include "optimizers/optimizer_registry.hpp"
#include "run/evocpg_schema.hpp"

namespace {

evocpg::config::Config paper_f1_config(const std::vector<std::string>& overrides = {}) {
  return evocpg::config::Config::load(EVOCPG_SOURCE_DIR "/configs/paper/f1.yaml", overrides,
                                      evocpg::evocpg_schema());
}

// One f1 evaluation of the paper's weights: 60 tau of the network, on its four-neuron
// reduction (range 0 = 1, the default) or on all eight neurons (0).
void BM_F1Evaluation(benchmark::State& state) {
  const auto config =
      paper_f1_config({std::string("f1.mirrored_half=") + (state.range(0) ? "true" : "false")});
  const evocpg::Problem problem = evocpg::make_problem(config);
  const std::vector<double> values = evocpg::current_values(config, problem);
  for (auto _ : state) {
    benchmark::DoNotOptimize(problem.objective->evaluate(values, 0, evocpg::Cancellation::never()));
  }
  state.counters["evaluations/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_F1Evaluation)->ArgName("mirrored_half")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

// A whole generation of the paper's f1 process (20 candidates) on N local threads.
void BM_F1Generation(benchmark::State& state) {
  const auto config = paper_f1_config();
  const evocpg::Problem problem = evocpg::make_problem(config);
  const auto optimizer = evocpg::make_optimizer(config, problem);
  evocpg::LocalEvaluator evaluator(*problem.objective, static_cast<int>(state.range(0)));
  std::vector<evocpg::Task> tasks;
  for (const auto& candidate : optimizer->ask())
    tasks.push_back({candidate.index, candidate.values, 0});
  for (auto _ : state)
    benchmark::DoNotOptimize(evaluator.evaluate(tasks, evocpg::Cancellation::never()));
  state.counters["evaluations/s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * tasks.size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_F1Generation)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The optimiser's own cost per generation (ask + tell) on De Jong F2, Han's settings.
void BM_QeaGenerationOverhead(benchmark::State& state) {
  const auto config = evocpg::config::Config::parse(
      "objective: dejong2\nqea: {population: 15, generations: 1000000}\n", "bench", {},
      evocpg::evocpg_schema());
  const evocpg::Problem problem = evocpg::make_problem(config);
  const auto optimizer = evocpg::make_optimizer(config, problem);
  std::vector<double> fitness;
  for (auto _ : state) {
    const auto& batch = optimizer->ask();
    fitness.clear();
    for (const auto& c : batch)
      fitness.push_back(
          problem.objective->evaluate(c.values, 0, evocpg::Cancellation::never()).fitness);
    optimizer->tell(fitness);
  }
}
BENCHMARK(BM_QeaGenerationOverhead)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();

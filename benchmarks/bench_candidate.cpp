// What an f2 candidate costs outside the physics: turning its values into the walk settings
// it is rolled out with. Range 0 = 1 is how objectives do it now (the walk spec compiled once,
// each value written through the setter bound at load); 0 is the former way, kept here as
// the reference: a copy of the whole config with each value validated into it, then every key
// read back by name. Compare them interleaved:
//   build/benchmarks/evocpg_bench --benchmark_filter=F2Candidate
//     --benchmark_repetitions=10 --benchmark_enable_random_interleaving=true (one line)
#include <benchmark/benchmark.h>

#include <vector>

#include "core/config/config.hpp"
#include "objectives/walk_spec.hpp"
#include "run/evocpg_schema.hpp"

namespace {

void BM_F2CandidateSettings(benchmark::State& state) {
  const auto config = evocpg::config::Config::load(EVOCPG_SOURCE_DIR "/configs/paper/fig8.yaml", {},
                                                   evocpg::evocpg_schema());
  const bool bound = state.range(0) != 0;
  const evocpg::WalkSpec spec = evocpg::compile_walk_spec(config);
  const std::vector<evocpg::SpecSetter> setters = evocpg::bind_walk_parameters(config);
  const std::vector<double> values{0.001, -0.002, 0.003, -0.004, 0.0025};
  for (auto _ : state) {
    if (bound) {
      benchmark::DoNotOptimize(evocpg::with_values(spec, setters, values).settings());
    } else {
      evocpg::config::Config copy = config;
      for (std::size_t i = 0; i < values.size(); ++i) {
        copy = copy.with_value(config.parameters()[i].spec.name, values[i]);
      }
      benchmark::DoNotOptimize(evocpg::compile_walk_spec(copy).settings());
    }
  }
}
BENCHMARK(BM_F2CandidateSettings)->ArgName("bound")->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

}  // namespace

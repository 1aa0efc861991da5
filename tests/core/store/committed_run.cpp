#include "tests/core/store/committed_run.hpp"

#include "core/store/sqlite_run_store.hpp"
#include "run/evocpg_schema.hpp"

namespace evocpg::testing {

store::GenerationRecord committed_generation(int generation, std::size_t candidates) {
  store::GenerationRecord g;
  g.generation = generation;
  g.best_fitness = 1.0 / (generation + 1);
  g.best_values = {0.25 * generation, -1.0, 1.0 / 3.0};
  g.wall_time_s = 0.125 * (generation + 1);
  g.optimizer_state = {{"after", generation}};
  double sum = 0.0;
  for (std::size_t i = 0; i < candidates; ++i) {
    store::EvaluationRecord e;
    e.generation = generation;
    e.index = i;
    e.values = {static_cast<double>(i), 0.5, -0.5};
    e.bits = i % 2 == 0 ? "0110" : "1001";
    const bool failed = i + 1 == candidates;
    e.result.evaluation.fitness = failed ? 1e10 : generation + 0.25 * static_cast<double>(i);
    e.result.evaluation.status = failed ? EvalStatus::failed : EvalStatus::ok;
    e.result.evaluation.reason = failed ? "threw: out of range" : "";
    e.result.evaluation.metrics = {{"steps", static_cast<double>(10 * i)}};
    e.result.worker = "host-" + std::to_string(i);
    e.result.wall_time_s = 0.001;
    sum += e.result.evaluation.fitness;
    g.evaluations.push_back(e);
  }
  g.mean_fitness = candidates == 0 ? 0.0 : sum / static_cast<double>(candidates);
  return g;
}

store::RunSummary committed_summary(int generations, std::size_t candidates,
                                    const std::string& status) {
  store::RunSummary s;
  s.status = status;
  s.generations = generations;
  s.evaluations = static_cast<std::size_t>(generations) * candidates;
  s.has_best = generations > 0;
  if (generations > 0) {
    const store::GenerationRecord last = committed_generation(generations - 1, 0);
    s.best_fitness = last.best_fitness;
    const char* const names[] = {"x1", "x2", "x3"};  // De Jong's sphere's variables
    for (std::size_t i = 0; i < last.best_values.size(); ++i) {
      s.best_parameters.emplace_back(names[i], last.best_values[i]);
    }
  }
  s.termination = status == "finished" ? "generation limit" : "";
  s.planned_generations = 10;
  return s;
}

config::Config committed_config() {
  return config::Config::parse("objective: dejong1\nseed: 7\n", "sphere.yaml", {}, evocpg_schema());
}

void commit_run(const std::filesystem::path& directory, int generations, std::size_t candidates,
                bool finish) {
  const auto store = store::SqliteRunStore::create(directory);
  store->begin(committed_config());
  for (int g = 0; g < generations; ++g) {
    store->commit(committed_generation(g, candidates),
                  committed_summary(g + 1, candidates, "running"));
  }
  if (finish) store->finish(committed_summary(generations, candidates, "finished"));
}

}  // namespace evocpg::testing

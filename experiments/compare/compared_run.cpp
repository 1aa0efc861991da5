#include "experiments/compare/compared_run.hpp"

#include <chrono>
#include <cmath>

#include "core/config/config.hpp"
#include "core/eval/json_number.hpp"
#include "core/eval/local_evaluator.hpp"
#include "core/eval/seeding.hpp"
#include "experiments/optimizer_factory.hpp"
#include "experiments/problem.hpp"

namespace evocpg::compare {

RunTrace run_compared(const ComparedProblem& compared, const ComparedOptimizer& contestant,
                      int seed) {
  std::vector<std::string> overrides = compared.overrides;
  overrides.insert(overrides.end(), contestant.overrides.begin(), contestant.overrides.end());
  overrides.push_back("seed=" + std::to_string(seed));
  const config::Config config = config::Config::load(compared.config, overrides);
  const Problem problem = make_problem(config);
  const auto optimizer = make_optimizer(config, problem);
  LocalEvaluator evaluator(*problem.objective, 1);

  RunTrace trace{compared.name, contestant.name, seed, {}, 0.0, 0, {}};
  const auto run_seed = static_cast<std::uint64_t>(seed);
  double best = compared.minimize ? HUGE_VAL : -HUGE_VAL;
  const auto start = std::chrono::steady_clock::now();
  while (!optimizer->done()) {
    const int generation = optimizer->generation();
    const std::vector<qea::Candidate>& batch = optimizer->ask();
    std::vector<Task> tasks;
    for (const auto& candidate : batch) {
      tasks.push_back(
          {candidate.index, candidate.values,
           derive_seed(run_seed, static_cast<std::uint64_t>(generation), candidate.index)});
    }
    const std::vector<TaskResult> results = evaluator.evaluate(tasks, Cancellation::never());
    std::vector<double> fitness;
    for (const TaskResult& result : results) {
      const double value = result.evaluation.fitness;
      fitness.push_back(value);
      if (!std::isnan(value) && (compared.minimize ? value < best : value > best)) best = value;
      trace.best_so_far.push_back(best);
    }
    trace.largest_batch = std::max(trace.largest_batch, static_cast<int>(batch.size()));
    optimizer->tell(fitness);
  }
  trace.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  trace.termination = optimizer->termination_reason();
  return trace;
}

nlohmann::json to_json(const RunTrace& trace) {
  nlohmann::json best = nlohmann::json::array();
  for (const double value : trace.best_so_far) best.push_back(json_number(value));
  return {{"problem", trace.problem},
          {"optimizer", trace.optimizer},
          {"seed", trace.seed},
          {"best_so_far", best},
          {"wall_time_s", trace.wall_time_s},
          {"largest_batch", trace.largest_batch},
          {"termination", trace.termination}};
}

RunTrace trace_from_json(const nlohmann::json& json) {
  RunTrace trace;
  trace.problem = json.at("problem").get<std::string>();
  trace.optimizer = json.at("optimizer").get<std::string>();
  trace.seed = json.at("seed").get<int>();
  for (const auto& value : json.at("best_so_far")) {
    trace.best_so_far.push_back(number_from_json(value));
  }
  trace.wall_time_s = json.at("wall_time_s").get<double>();
  trace.largest_batch = json.at("largest_batch").get<int>();
  trace.termination = json.at("termination").get<std::string>();
  return trace;
}

}  // namespace evocpg::compare

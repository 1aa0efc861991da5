#include "experiments/compare/compared_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/config/config.hpp"
#include "core/eval/local_evaluator.hpp"
#include "core/json/json_number.hpp"
#include "objectives/problem.hpp"
#include "optimizers/optimizer_registry.hpp"
#include "run/evocpg_schema.hpp"
#include "run/generation_loop.hpp"

namespace evocpg::compare {

namespace {

// The best fitness after each evaluation, in the order evaluated: the comparison's anytime
// curve. NaN (a failed evaluation without a fitness) never becomes the best.
class AnytimeCurve final : public GenerationObserver {
 public:
  AnytimeCurve(RunTrace& trace, bool minimize)
      : trace_(trace), minimize_(minimize), best_(minimize ? HUGE_VAL : -HUGE_VAL) {}

  void generation_done(const GenerationOutcome& outcome) override {
    for (const TaskResult& result : outcome.results) {
      const double value = result.evaluation.fitness;
      if (!std::isnan(value) && (minimize_ ? value < best_ : value > best_)) best_ = value;
      trace_.best_so_far.push_back(best_);
    }
    trace_.largest_batch = std::max(trace_.largest_batch, static_cast<int>(outcome.batch.size()));
  }

 private:
  RunTrace& trace_;
  bool minimize_;
  double best_;
};

}  // namespace

RunTrace run_compared(const ComparedProblem& compared, const ComparedOptimizer& contestant,
                      int seed) {
  std::vector<std::string> overrides = compared.overrides;
  overrides.insert(overrides.end(), contestant.overrides.begin(), contestant.overrides.end());
  overrides.push_back("seed=" + std::to_string(seed));
  const config::Config config =
      config::Config::load(compared.config, overrides, evocpg::evocpg_schema());
  const Problem problem = make_problem(config);
  const auto optimizer = make_optimizer(config, problem);
  LocalEvaluator evaluator(*problem.objective, 1);

  RunTrace trace{compared.name, contestant.name, seed, {}, 0.0, 0, {}};
  AnytimeCurve curve(trace, compared.minimize);
  GenerationObserver* const observers[] = {&curve};
  const auto start = std::chrono::steady_clock::now();
  run_generations(*optimizer, evaluator, static_cast<std::uint64_t>(seed), observers,
                  Cancellation::never());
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

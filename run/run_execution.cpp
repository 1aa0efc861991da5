#include "run/run_execution.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <vector>

#include "objectives/objective_registry.hpp"
#include "objectives/problem.hpp"
#include "optimizers/optimizer_registry.hpp"
#include "run/optimization_run.hpp"
#include "run/progress.hpp"
#include "run/stop_signal.hpp"

namespace evocpg {

store::RunSummary execute_run(const config::Config& config, const std::string& label,
                              const std::filesystem::path& directory, store::RunStore& store,
                              const EvaluatorProvider& evaluators, const SharedRun* shared) {
  const Problem problem = make_problem(config);
  const auto optimizer = make_optimizer(config, problem);
  const std::unique_ptr<Evaluator> evaluator = evaluators.make(config, problem);
  fmt::print(stderr, "evocpg run: {} ({}), config {}, {} -> {}\n", label,
             objective_description(config), config.hash(), evaluator->description(),
             directory.string());
  ProgressReporter progress(planned_generations(config), *evaluator,
                            shared == nullptr && ProgressReporter::stderr_is_terminal(), stderr,
                            shared != nullptr ? shared->name + ": " : "");
  std::vector<GenerationObserver*> observers{&progress};
  if (shared != nullptr && shared->observer != nullptr) observers.push_back(shared->observer);
  const store::RunSummary summary =
      run_optimization(config, problem, *optimizer, *evaluator, store, observers,
                       shared != nullptr ? shared->stop : stop_requested);
  progress.finish();

  std::string result =
      fmt::format("run {}: {} after {} generations, {} evaluations\n", directory.string(),
                  summary.status, summary.generations, summary.evaluations);
  if (summary.has_best) {
    result += fmt::format("best fitness {:.10g}", summary.best_fitness);
    if (summary.best_parameters.size() <= 8) {
      for (const auto& [name, value] : summary.best_parameters) {
        result += fmt::format("  {} = {:.10g}", name, value);
      }
    }
    result += "\n";
  }
  // One write, so that the results of concurrent runs never interleave within a line.
  fmt::print("{}", result);
  std::fflush(stdout);
  return summary;
}

int exit_status_of(const store::RunSummary& summary) {
  return summary.status == "interrupted" ? 130 : 0;
}

}  // namespace evocpg

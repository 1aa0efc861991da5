#include "tests/core/store/interrupted_run.hpp"

#include "core/eval/local_evaluator.hpp"
#include "core/store/sqlite_run_store.hpp"
#include "objectives/problem.hpp"
#include "optimizers/optimizer_registry.hpp"
#include "run/optimization_run.hpp"

namespace evocpg::testing {

namespace {

// Cancels the run once `generations` are committed (the store is the first observer).
class StopAfter final : public GenerationObserver {
 public:
  StopAfter(int generations, Cancellation& stop) : generations_(generations), stop_(stop) {}
  void generation_done(const GenerationOutcome& outcome) override {
    if (outcome.generation + 1 >= generations_) stop_.cancel();
  }

 private:
  int generations_;
  Cancellation& stop_;
};

}  // namespace

void run_interrupted(const std::filesystem::path& directory, const config::Config& config,
                     int generations) {
  const Problem problem = make_problem(config);
  const auto optimizer = make_optimizer(config, problem);
  LocalEvaluator evaluator(*problem.objective, 1);
  const auto store = store::SqliteRunStore::create(directory);
  Cancellation stop;
  StopAfter stop_after(generations, stop);
  GenerationObserver* observers[] = {&stop_after};
  run_optimization(config, problem, *optimizer, evaluator, *store, observers, stop);
}

}  // namespace evocpg::testing

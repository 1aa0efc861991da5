#pragma once

#include <atomic>

#include "core/config/config.hpp"
#include "core/eval/evaluator.hpp"
#include "core/store/run_store.hpp"
#include "experiments/problem.hpp"
#include "experiments/progress.hpp"
#include "qea/optimizer.hpp"

namespace evocpg {

// The generation loop of design.md: ask the optimiser, evaluate the batch, tell, commit.
// Continues after the last generation the store holds, if any. Stops after the current
// generation when `stop` becomes true (the run is then "interrupted" and everything computed
// so far is committed).
store::RunSummary run_optimization(const config::Config& config, const Problem& problem,
                                   qea::Optimizer& optimizer, Evaluator& evaluator,
                                   store::RunStore& store, ProgressReporter* progress,
                                   const std::atomic<bool>& stop);

}  // namespace evocpg

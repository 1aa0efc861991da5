#pragma once

#include "core/config/config.hpp"
#include "core/eval/cancellation.hpp"
#include "core/eval/evaluator.hpp"
#include "core/store/run_store.hpp"
#include "experiments/problem.hpp"
#include "experiments/progress.hpp"
#include "qea/optimizer.hpp"

namespace evocpg {

// The generation loop: ask the optimiser, evaluate the batch, tell, commit.
// Continues after the last generation the store holds, if any. Once `stop` is cancelled the
// evaluator abandons the current generation, which is not committed; the run is then
// "interrupted" with every generation before it committed.
store::RunSummary run_optimization(const config::Config& config, const Problem& problem,
                                   qea::Optimizer& optimizer, Evaluator& evaluator,
                                   store::RunStore& store, ProgressReporter* progress,
                                   const Cancellation& stop);

}  // namespace evocpg

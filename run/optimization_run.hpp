#pragma once

#include <span>

#include "core/config/config.hpp"
#include "core/eval/cancellation.hpp"
#include "core/eval/evaluator.hpp"
#include "core/optimize/optimizer.hpp"
#include "core/store/run_store.hpp"
#include "objectives/problem.hpp"
#include "run/generation_loop.hpp"

namespace evocpg {

// A run of the generation loop into a run store: every completed generation is committed
// (its evaluations, the optimiser's state after it, the run's summary so far), then shown
// to `observers`. Continues after the last generation the store holds, if any. Once `stop`
// is cancelled the evaluator abandons the current generation, which is not committed; the
// run is then "interrupted" with every generation before it committed.
store::RunSummary run_optimization(const config::Config& config, const Problem& problem,
                                   Optimizer& optimizer, Evaluator& evaluator,
                                   store::RunStore& store,
                                   std::span<GenerationObserver* const> observers,
                                   const Cancellation& stop);

}  // namespace evocpg

#pragma once

#include <span>
#include <vector>

#include "core/eval/cancellation.hpp"
#include "core/eval/evaluator.hpp"
#include "core/optimize/optimizer.hpp"

namespace evocpg {

// One generation as the loop saw it, after the optimiser was told its fitnesses.
struct GenerationOutcome {
  int generation = 0;
  const std::vector<Candidate>& batch;
  const std::vector<TaskResult>& results;
  const Optimizer& optimizer;  // already told, so best() includes this generation
  double mean_fitness = 0.0;   // of the results, summed in batch order (0 for none)
  double wall_time_s = 0.0;    // ask, evaluate and tell
  int workers = 0;             // the evaluator's at the end of the generation
  BatchStats stats;            // where the evaluation's time went (the evaluator's record)
};

// What follows a run as it goes: the run store, the progress line, a comparison's anytime
// curve. Called once per completed generation, in order.
class GenerationObserver {
 public:
  virtual ~GenerationObserver() = default;
  virtual void generation_done(const GenerationOutcome& outcome) = 0;
};

// The generation loop of every optimisation: ask the optimiser for a batch, evaluate it as
// tasks seeded by (run seed, generation, candidate index), tell the fitnesses, tell the
// observers; until the optimiser is done or `stop` is cancelled. A batch interrupted by
// `stop` is neither told nor observed, so the optimiser stays at the last completed
// generation. Returns true when the optimiser is done.
bool run_generations(Optimizer& optimizer, Evaluator& evaluator, std::uint64_t run_seed,
                     std::span<GenerationObserver* const> observers, const Cancellation& stop);

}  // namespace evocpg

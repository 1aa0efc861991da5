#pragma once

#include <cstdint>
#include <span>

#include "core/eval/cancellation.hpp"
#include "core/eval/evaluation.hpp"

namespace evocpg {

// A fitness function built once from a config (its immutable "model": instance data, robot,
// fixed parameters) and then called for many candidates. evaluate() must be pure: the same
// values and seed give the same Evaluation on any thread, process or machine.
class Objective {
 public:
  virtual ~Objective() = default;

  // `values` follow the order of the search space the objective was built with; `seed` is
  // derive_seed(run seed, generation, candidate index), the only randomness allowed. A long
  // evaluation polls `cancellation` and, once it is cancelled, returns at once with status
  // `cancelled`; a short one may ignore it.
  virtual Evaluation evaluate(std::span<const double> values, std::uint64_t seed,
                              const Cancellation& cancellation) const = 0;

  // The fitness recorded when an evaluation cannot produce one (it threw, or a worker failed
  // it): the worst value the optimiser should ever see from this objective.
  virtual double failure_fitness() const = 0;
};

}  // namespace evocpg

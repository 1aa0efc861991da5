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

  // An evaluation may be made of independent parts (f2 under disturbance scenarios: one walk
  // each), which evaluators may run as tasks of their own and the master combines: how many
  // (1: an evaluation is one piece).
  virtual int parts() const { return 1; }
  // Part `part` (0 <= part < parts()) of the evaluation of `values` in `generation`: the
  // generation is what parts may depend on besides the values (which scenarios a walk faces).
  virtual Evaluation evaluate_part(std::span<const double> values, std::uint64_t seed,
                                   int generation, int part,
                                   const Cancellation& cancellation) const;
  // The evaluation the parts of one candidate make together, in part order.
  virtual Evaluation combine(std::span<const Evaluation> parts, int generation) const;
};

// The whole evaluation of `values` in `generation`: every part in order, combined (for an
// objective of one part, what evaluate() gives). An objective of several parts evaluated in
// one place and part by part on many gives the same bits.
Evaluation evaluate_whole(const Objective& objective, std::span<const double> values,
                          std::uint64_t seed, int generation, const Cancellation& cancellation);

}  // namespace evocpg

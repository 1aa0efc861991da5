#pragma once

#include <cstdint>
#include <string>

#include "core/eval/evaluation.hpp"

namespace evocpg::dds {

// Results verified by computing them again (evaluator.verify, README, Security). Every
// evaluation is a pure function of its task, so a second computation settles a result
// exactly: on another worker, or in the master, which the run trusts.
//
// Whether the result of the task seeded `seed` is computed a second time, for a `fraction`
// of the tasks. The seed is derive_seed(run seed, generation, candidate), so the choice is
// that of (run seed, generation, candidate): the same on resume, on any workers, and
// unrelated to the randomness the objective draws from the seed.
bool chosen_for_verification(std::uint64_t seed, double fraction);

// Whether two computations of one task agree: fitness, status, reason and every metric bit
// for bit, but the metrics that record wall time (named wall_time...), which differ between
// any two computations.
bool same_evaluation(const Evaluation& a, const Evaluation& b);
// What differs between them, for the log and the store ("fitness 1.5 against 2.5").
std::string evaluation_difference(const Evaluation& a, const Evaluation& b);

}  // namespace evocpg::dds

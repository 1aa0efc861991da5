#include "objectives/f1_objective.hpp"

#include "cpg/f1.hpp"

namespace evocpg {

F1Objective::F1Objective(const config::Config& config)
    : spec_(compile_walk_spec(config)), setters_(bind_walk_parameters(config)) {}

// One f1 rollout (Table I's settings) takes about a millisecond, so a cancellation is
// noticed between evaluations and the rollout itself need not poll.
Evaluation F1Objective::evaluate(std::span<const double> values, std::uint64_t,
                                 const Cancellation&) const {
  const WalkSpec spec = with_values(spec_, setters_, values);
  return cpg::evaluate_f1(spec.cpg, spec.gait.uz, spec.f1);
}

double F1Objective::failure_fitness() const {
  return spec_.f1.penalty;
}

}  // namespace evocpg

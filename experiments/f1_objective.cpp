#include "experiments/f1_objective.hpp"

#include <stdexcept>

#include "core/cpg/f1.hpp"
#include "experiments/config_views.hpp"

namespace evocpg {

config::Config with_values(const config::Config& base, const std::vector<std::string>& paths,
                           std::span<const double> values) {
  if (values.size() != paths.size()) {
    throw std::invalid_argument("expected " + std::to_string(paths.size()) + " values, got " +
                                std::to_string(values.size()));
  }
  config::Config config = base;
  for (std::size_t i = 0; i < paths.size(); ++i) config = config.with_value(paths[i], values[i]);
  return config;
}

F1Objective::F1Objective(config::Config base, std::vector<std::string> paths)
    : base_(std::move(base)), paths_(std::move(paths)) {}

// One f1 rollout (Table I's settings) takes about a millisecond, so a cancellation is
// noticed between evaluations and the rollout itself need not poll.
Evaluation F1Objective::evaluate(std::span<const double> values, std::uint64_t,
                                 const Cancellation&) const {
  const config::Config config = with_values(base_, paths_, values);
  return cpg::evaluate_f1(matsuoka_params(config), config.real("gait.uz"), f1_params(config));
}

double F1Objective::failure_fitness() const {
  return base_.real("f1.penalty");
}

}  // namespace evocpg

#pragma once

#include <vector>

#include "core/config/config.hpp"
#include "core/eval/objective.hpp"
#include "objectives/walk_spec.hpp"

namespace evocpg {

// Eq 23 over any keys of the walk spec: each candidate's values are written into the spec
// compiled from the config, and f1 is measured on the free-running network it describes.
class F1Objective final : public Objective {
 public:
  // The config's own spec and `parameters:` (a key the spec does not hold is a ConfigError).
  explicit F1Objective(const config::Config& config);

  Evaluation evaluate(std::span<const double> values, std::uint64_t seed,
                      const Cancellation& cancellation) const override;
  double failure_fitness() const override;

 private:
  WalkSpec spec_;
  std::vector<SpecSetter> setters_;
};

}  // namespace evocpg

#pragma once

#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/eval/objective.hpp"

namespace evocpg {

// Eq 23 over any config keys: each candidate's values are written into the base config at
// `paths`, and f1 is measured on the free-running network that config describes.
class F1Objective final : public Objective {
 public:
  F1Objective(config::Config base, std::vector<std::string> paths);

  Evaluation evaluate(std::span<const double> values, std::uint64_t seed,
                      const Cancellation& cancellation) const override;
  double failure_fitness() const override;

 private:
  config::Config base_;
  std::vector<std::string> paths_;
};

// The config with `values` written at `paths` (validated like a value in a file).
config::Config with_values(const config::Config& base, const std::vector<std::string>& paths,
                           std::span<const double> values);

}  // namespace evocpg

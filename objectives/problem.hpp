#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/eval/objective.hpp"
#include "core/eval/search_space.hpp"

namespace evocpg {

// Everything the generation loop needs to know about what it optimises: the objective, the
// space its candidates live in, the direction, and a repair for constrained encodings.
struct Problem {
  std::unique_ptr<Objective> objective;
  SearchSpace space;
  Repair repair;  // empty unless the encoding has constraints (knapsack)
  bool minimize = true;
  // For objectives over config keys: the keys, in the order of the search space.
  std::vector<std::string> config_paths;
};

// Builds the problem the config's `objective` names, as the objective registry makes it.
// Throws config::ConfigError for a config that cannot describe it (a benchmark given a
// `parameters:` section, a parameter the objective does not read).
Problem make_problem(const config::Config& config);

// The values of the config's own optimised keys (what `evocpg eval` evaluates).
std::vector<double> current_values(const config::Config& config, const Problem& problem);

// For objectives over config keys: the search space of the config's `parameters:`.
void use_config_parameters(const config::Config& config, Problem& problem);

// For objectives with a search space of their own: throws config::ConfigError at the
// `parameters:` section when the config has one.
void require_no_parameters(const config::Config& config);

}  // namespace evocpg

#pragma once

#include <vector>

#include "core/config/config.hpp"
#include "core/eval/problem.hpp"

namespace evocpg {

// Builds the problem the config's `objective` names, as the objective registry makes it.
// Throws config::ConfigError for a config that cannot describe it (a benchmark given a
// `parameters:` section, a parameter the objective does not read).
Problem make_problem(const config::Config& config);

// Throws config::ConfigError at the first `parameters:` entry the objective does not read
// (objective_ignores): a dimension that would change nothing. Called where a config is read
// from its file, not for stored runs, which keep computing what they computed.
void refuse_parameters_changing_nothing(const config::Config& config);

// The values of the config's own optimised keys (what `evocpg eval` evaluates).
std::vector<double> current_values(const config::Config& config, const Problem& problem);

// For objectives over config keys: the search space of the config's `parameters:`.
void use_config_parameters(const config::Config& config, Problem& problem);

// For objectives with a search space of their own: throws config::ConfigError at the
// `parameters:` section when the config has one.
void require_no_parameters(const config::Config& config);

}  // namespace evocpg

#pragma once

#include "core/config/value.hpp"
#include "core/eval/search_space.hpp"

namespace evocpg::config {

// An entry of the `parameters:` section: the config key the optimiser sets (spec.name is its
// path), binary-coded as the search space codes it, and where the entry was written, for
// errors about it.
struct OptimizedParameter {
  ParameterSpec spec;
  Location where;
};

}  // namespace evocpg::config

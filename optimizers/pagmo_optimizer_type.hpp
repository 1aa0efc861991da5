#pragma once

#include "optimizers/optimizer_registry.hpp"

namespace evocpg {

// `optimizer.kind: pagmo`: pagmo2's algorithms (pagmo.algorithm, pagmo_algorithms.hpp) through
// PagmoOptimizer, over the parameters' [min, max], or over the bit strings of a binary
// problem for the algorithms that search integers (sga, gaco).
OptimizerType pagmo_optimizer_type();

}  // namespace evocpg

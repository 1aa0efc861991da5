#pragma once

#include <vector>

#include "optimizers/optimizer_registry.hpp"

namespace evocpg {

// The optimisers evocpg comes with, in the order `optimizer.kind` lists them: Han & Kim's QEA
// (with an optional NLopt polish), the NLopt algorithms, random search, and pagmo2's
// algorithms (pagmo_optimizer_type.hpp).
std::vector<OptimizerType> builtin_optimizers();

}  // namespace evocpg

#pragma once

#include "core/config/schema.hpp"

namespace evocpg {

// The schema of every evocpg config: the run's own keys (description, objective, seed), then
// the keys each registered objective declares, the optimisers', the evaluators' and those of
// `evocpg trace`. Built on first use from the objective registry, which is closed to new
// objectives from then on.
const config::Schema& evocpg_schema();

}  // namespace evocpg

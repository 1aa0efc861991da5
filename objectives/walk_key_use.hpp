#pragma once

#include <string>
#include <string_view>

#include "core/config/config.hpp"

namespace evocpg {

// Of the walk's sections (walk_spec_keys) and the scenarios, the keys whose value cannot
// change an objective's result under the rest of `config`, and why: an empty string for a
// key the objective reads. A config that optimises such a key is refused, and one that sets
// it is warned (run/key_use.hpp).
//
// f1 is the free-running network alone: it reads the cpg section but its control step, the
// band u_z and the f1 section.
std::string f1_ignores(std::string_view key, const config::Config& config);
// f2 is the walk: every section but f1's; of the physics, the engine's keys only (Bullet's
// sim.* or MuJoCo's mujoco.*); the feedback gains only with feedback.enabled, a push's time
// and duration only with an impulse, the scenarios' ranges only with scenarios.count > 0.
std::string f2_ignores(std::string_view key, const config::Config& config);

}  // namespace evocpg

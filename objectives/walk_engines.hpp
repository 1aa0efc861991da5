#pragma once

#include <string>
#include <string_view>

#include "core/config/config.hpp"

namespace evocpg {

// Whether walks of `config` run in `engine` (bullet, mujoco): sim.engine's walk, or the
// scenarios' when scenarios.count > 0 and scenarios.engine names engines of its own.
bool walks_in(std::string_view engine, const config::Config& config);

// The engines the walks of `config` run in, as a run's header names them: "bullet",
// "mujoco" or "bullet and mujoco".
std::string walk_engines(const config::Config& config);

}  // namespace evocpg

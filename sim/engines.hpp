#pragma once

#include <memory>

#include "sim/world.hpp"

namespace evocpg::sim {

// The engines behind World, one file each; make_world() checks the arguments every engine
// needs and calls the one WorldSettings::engine names.
std::unique_ptr<World> make_bullet_world(std::shared_ptr<const RobotModel> model,
                                         const WorldSettings& settings,
                                         const InitialState& initial);  // bullet_world.cpp
std::unique_ptr<World> make_mujoco_world(std::shared_ptr<const RobotModel> model,
                                         const WorldSettings& settings,
                                         const InitialState& initial);  // mujoco_world.cpp

}  // namespace evocpg::sim

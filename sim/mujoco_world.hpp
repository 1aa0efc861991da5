#pragma once

#include <memory>

#include "sim/world.hpp"

namespace evocpg::sim {

// The MuJoCo engine behind World (mujoco_world.cpp); make_world() calls it for Engine::mujoco.
std::unique_ptr<World> make_mujoco_world(std::shared_ptr<const RobotModel> model,
                                         const WorldSettings& settings,
                                         const InitialState& initial);

}  // namespace evocpg::sim

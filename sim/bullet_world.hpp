#pragma once

#include <memory>

#include "sim/world.hpp"

namespace evocpg::sim {

// The Bullet engine behind World (bullet_world.cpp); make_world() calls it for Engine::bullet.
std::unique_ptr<World> make_bullet_world(std::shared_ptr<const RobotModel> model,
                                         const WorldSettings& settings,
                                         const InitialState& initial);

}  // namespace evocpg::sim

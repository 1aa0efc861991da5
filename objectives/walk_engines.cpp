#include "objectives/walk_engines.hpp"

namespace evocpg {

bool walks_in(std::string_view engine, const config::Config& config) {
  if (config.integer("scenarios.count") > 0) {
    const std::string& scenarios = config.text("scenarios.engine");
    if (scenarios == "both") return true;
    if (scenarios != "config") return scenarios == engine;
  }
  return config.text("sim.engine") == engine;
}

std::string walk_engines(const config::Config& config) {
  const bool bullet = walks_in("bullet", config);
  const bool mujoco = walks_in("mujoco", config);
  if (bullet && mujoco) return "bullet and mujoco";
  return bullet ? "bullet" : "mujoco";
}

}  // namespace evocpg

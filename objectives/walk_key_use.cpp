#include "objectives/walk_key_use.hpp"

#include <array>

#include "objectives/walk_engines.hpp"

namespace evocpg {

namespace {

bool in_section(std::string_view key, std::string_view section) {
  return key.size() > section.size() && key.substr(0, section.size()) == section &&
         key[section.size()] == '.';
}

// The sim.* keys that only the Bullet engine reads (their documentation says "Bullet:").
constexpr std::array kBulletOnly{
    std::string_view{"sim.iterations"},
    std::string_view{"sim.articulated_warmstarting"},
    std::string_view{"sim.implicit_cone_friction"},
    std::string_view{"sim.merge_rigid_links"},
    std::string_view{"sim.soft_contact"},
    std::string_view{"sim.contact_stiffness"},
    std::string_view{"sim.contact_damping"},
};

bool bullet_only(std::string_view key) {
  for (const std::string_view bullet : kBulletOnly) {
    if (key == bullet) return true;
  }
  return false;
}

bool optimised(const config::Config& config, std::string_view key) {
  for (const config::OptimizedParameter& parameter : config.parameters()) {
    if (parameter.spec.name == key) return true;
  }
  return false;
}

}  // namespace

std::string f1_ignores(std::string_view key, const config::Config&) {
  const bool reads =
      in_section(key, "cpg") ? key != "cpg.dt" : key == "gait.uz" || in_section(key, "f1");
  return reads ? ""
               : "f1 evaluates the free-running network: it reads the cpg section (but cpg.dt), "
                 "gait.uz and the f1 section";
}

std::string f2_ignores(std::string_view key, const config::Config& config) {
  if (in_section(key, "f1")) return "the f1 section is f1's; f2 scores a walk (eq 24)";
  if (in_section(key, "mujoco") && !walks_in("mujoco", config)) {
    return "a MuJoCo key, and the walks are in Bullet (sim.engine)";
  }
  if (bullet_only(key)) {
    if (!walks_in("bullet", config))
      return "a Bullet key, and the walks are in MuJoCo (sim.engine)";
    if ((key == "sim.contact_stiffness" || key == "sim.contact_damping") &&
        !config.boolean("sim.soft_contact")) {
      return "the pads are rigid (sim.soft_contact: false)";
    }
  }
  if (in_section(key, "feedback") && key != "feedback.enabled" &&
      !config.boolean("feedback.enabled")) {
    return "feedback.enabled is false";
  }
  if ((key == "walk.push_time" || key == "walk.push_duration") &&
      config.real("walk.push_impulse") == 0.0 && !optimised(config, "walk.push_impulse")) {
    return "walk.push_impulse is 0: there is no push";
  }
  if (in_section(key, "scenarios") && key != "scenarios.count" &&
      config.integer("scenarios.count") == 0) {
    return "scenarios.count is 0: the walk is the config's own";
  }
  return "";
}

}  // namespace evocpg

#include "objectives/objective_registry.hpp"

#include <algorithm>

#include "objectives/builtin_objectives.hpp"

namespace evocpg {

ObjectiveRegistry& objective_registry() {
  static ObjectiveRegistry registry = [] {
    ObjectiveRegistry builtins("objective");
    for (ObjectiveType& type : builtin_objectives()) builtins.add(std::move(type));
    return builtins;
  }();
  return registry;
}

std::string objective_description(const config::Config& config) {
  const std::string& name = config.text("objective");
  const ObjectiveType* type = objective_registry().find(name);
  if (type == nullptr || !type->engines) return name;
  return name + ", walks in " + type->engines(config);
}

std::string objective_ignores(std::string_view key, const config::Config& config) {
  const std::string& name = config.text("objective");
  const ObjectiveType* type = objective_registry().find(name);
  if (!type) return "";  // make_problem refuses the objective itself
  const bool declared = std::any_of(type->keys.begin(), type->keys.end(),
                                    [&](const config::FieldSpec& k) { return k.path == key; });
  if (!declared) return "objective " + name + " has no such setting";
  return type->ignores ? type->ignores(key, config) : "";
}

}  // namespace evocpg

#include "objectives/objective_registry.hpp"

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

}  // namespace evocpg

#include "objectives/objective_registry.hpp"

#include <algorithm>
#include <stdexcept>

#include "objectives/builtin_objectives.hpp"

namespace evocpg {

void ObjectiveRegistry::add(ObjectiveType type) {
  if (sealed_) {
    throw std::logic_error("objective " + type.name +
                           " added after the config schema was built; add objectives first");
  }
  if (find(type.name)) throw std::logic_error("objective " + type.name + " added twice");
  types_.push_back(std::move(type));
}

const ObjectiveType* ObjectiveRegistry::find(std::string_view name) const {
  const auto found = std::find_if(types_.begin(), types_.end(),
                                  [&](const ObjectiveType& type) { return type.name == name; });
  return found == types_.end() ? nullptr : &*found;
}

ObjectiveRegistry& objective_registry() {
  static ObjectiveRegistry registry = [] {
    ObjectiveRegistry builtins;
    for (ObjectiveType& type : builtin_objectives()) builtins.add(std::move(type));
    return builtins;
  }();
  return registry;
}

}  // namespace evocpg

#pragma once

#include <algorithm>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace evocpg::config {

// The kinds of one plug-in (objectives, optimisers) a config may name, each with the config
// keys it declares. A program adds its own before it reads its first config: once a schema
// has been built from the registry (seal()), configs read before would not know the keys of
// a kind added later, so add() refuses. `Type` has a `name`.
template <class Type>
class PluginRegistry {
 public:
  // `plugin` names the kind of plug-in in messages ("objective", "optimizer").
  explicit PluginRegistry(std::string plugin) : plugin_(std::move(plugin)) {}

  // Throws std::logic_error for a name already taken, or once sealed.
  void add(Type type) {
    if (sealed_) {
      throw std::logic_error(plugin_ + " " + type.name +
                             " added after the config schema was built; add " + plugin_ +
                             "s first");
    }
    if (find(type.name)) throw std::logic_error(plugin_ + " " + type.name + " added twice");
    types_.push_back(std::move(type));
  }
  const Type* find(std::string_view name) const {
    const auto found = std::find_if(types_.begin(), types_.end(),
                                    [&](const Type& type) { return type.name == name; });
    return found == types_.end() ? nullptr : &*found;
  }
  const std::vector<Type>& types() const { return types_; }
  // Called when a schema is made of the registered types; add() is refused from then on.
  void seal() { sealed_ = true; }

 private:
  std::string plugin_;
  std::vector<Type> types_;
  bool sealed_ = false;
};

}  // namespace evocpg::config

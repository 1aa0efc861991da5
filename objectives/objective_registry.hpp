#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/config/config.hpp"
#include "core/config/plugin_registry.hpp"
#include "core/config/schema.hpp"
#include "objectives/problem.hpp"

namespace evocpg {

// One kind of objective a config may name (`objective: NAME`): how to build its problem from
// a config, and the config keys it declares. Adding an objective to evocpg is adding one of
// these; the schema, the command line and the evaluators need no change.
struct ObjectiveType {
  std::string name;
  std::string summary;  // one line, listed in the documentation of the `objective` key
  // The objective's own keys (its section). A key that several objectives read (the cpg
  // section, read by f1 and f2) is declared by each of them, identically.
  std::vector<config::FieldSpec> keys;
  std::vector<config::CountLimit> count_limits;
  // From a config validated against a schema holding `keys`; throws config::ConfigError for
  // a config the objective cannot work with.
  std::function<Problem(const config::Config&)> make;
  // Why a key of `keys` cannot change the objective's result under the rest of the config
  // (f2 reads Bullet's keys only when it walks in Bullet), or "" when it can; an empty
  // function: every one of them can. A config that optimises such a key is refused, and one
  // that sets it is warned.
  std::function<std::string(std::string_view key, const config::Config&)> ignores;
  // For an objective that walks the robot: the physics engines its walks of a config run in
  // (walk_engines), which a run names in its header. Empty for the others.
  std::function<std::string(const config::Config&)> engines = {};
};

// What a run's header says of the config's objective: its name, and the engines its walks run
// in for one that walks ("f2, walks in bullet").
std::string objective_description(const config::Config& config);

// Why the config's objective cannot be changed by `key` (ObjectiveType::ignores, or a key its
// type does not declare), or "" when it reads it.
std::string objective_ignores(std::string_view key, const config::Config& config);

using ObjectiveRegistry = config::PluginRegistry<ObjectiveType>;

// The objectives of this program: the built-in ones (builtin_objectives.hpp), then whatever
// the program added before it read its first config.
ObjectiveRegistry& objective_registry();

}  // namespace evocpg

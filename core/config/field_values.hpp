#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "core/config/schema.hpp"
#include "core/config/value.hpp"

namespace evocpg::config {

// What a field accepts, as an error message says it: "a number", "one of bullet, mujoco".
std::string kind_name(const FieldSpec& field);

// Throws ConfigError at `where` when `v` is outside the field's bounds.
void check_bounds(const FieldSpec& field, double v, const Location& where);

// Checks a value already of a C++ type against its field (type, range, choices) and returns
// it in the field's own type; used for values from YAML and for values set by the optimiser
// alike.
Value validated(const FieldSpec& field, const Value& value, const Location& where);

// The C++ value a YAML scalar spells, typed by what the field expects so that, e.g., a
// quoted "1.5" is a string and not a number.
Value value_from_yaml(const FieldSpec& field, const YAML::Node& node, const Location& where);

}  // namespace evocpg::config

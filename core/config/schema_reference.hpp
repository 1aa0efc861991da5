#pragma once

#include <string>

#include "core/config/schema.hpp"

namespace evocpg::config {

enum class ReferenceFormat { text, markdown };

// Every key of `schema`, section by section in declaration order: type, default, range, unit
// and meaning, as `evocpg config reference` prints it (docs/config.md is its markdown).
std::string schema_reference(const Schema& schema, ReferenceFormat format);

// "real", "integer", "boolean", "text" or "one of a | b".
std::string kind_description(const FieldSpec& field);
// "(0, 1]", "≥ 0", "any" from the field's bounds.
std::string range_description(const FieldSpec& field);

}  // namespace evocpg::config

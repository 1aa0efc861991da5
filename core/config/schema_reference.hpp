#pragma once

#include <string>
#include <vector>

#include "core/config/schema.hpp"

namespace evocpg::config {

enum class ReferenceFormat { text, markdown };

// Every key of `schema`, section by section in declaration order: type, default, range, unit
// and meaning, as `evocpg config reference` prints it (docs/config.md is its markdown).
// Then the fields of a `parameters:` entry and of `sweep:`, which are not keys of the schema.
// `sections` (their names: cpg, qea, ...; "top" for the top-level keys; parameters, sweep)
// keeps only those;
// empty keeps every one. Throws std::invalid_argument naming a section the schema lacks and
// listing those it has.
std::string schema_reference(const Schema& schema, ReferenceFormat format,
                             const std::vector<std::string>& sections = {});

// "real", "integer", "boolean", "text" or "one of a | b".
std::string kind_description(const FieldSpec& field);
// "(0, 1]", "≥ 0", "any" from the field's bounds.
std::string range_description(const FieldSpec& field);

}  // namespace evocpg::config

#include "core/config/parameters.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <variant>

#include "core/config/config_error.hpp"
#include "core/config/field_values.hpp"
#include "core/config/unknown_key.hpp"
#include "core/config/yaml_nodes.hpp"

namespace evocpg::config {

const FieldSpec& ParametersParser::optimizable_field(const std::string& path,
                                                     const Location& where) const {
  const FieldSpec* field = schema_.find(path);
  if (!field) throw unknown_key(schema_, "parameters." + path, where, "parameters.");
  if (field->kind != Kind::real) {
    throw ConfigError(
        where, "parameters." + path,
        "only real-valued keys can be optimised, and " + path + " is " + kind_name(*field));
  }
  return *field;
}

void ParametersParser::parse_section(const YAML::Node& section, const std::string& source,
                                     WrittenKeys& written) {
  if (section.IsNull()) return;
  if (!section.IsMap()) {
    throw ConfigError(location_of(section, source), "parameters",
                      "expected a map from config keys to {min, max, bits}");
  }
  for (const auto& item : section) {
    const Location where = location_of(item.first, source);
    const std::string path = key_text(item.first);
    optimizable_field(path, where);
    written.note("parameters." + path, where);
    if (!item.second.IsMap()) {
      throw ConfigError(where, "parameters." + path, "expected a map with min, max and bits");
    }
    OptimizedParameter parameter{ParameterSpec{path, 0.0, 0.0, 16}, where};
    bool has_min = false;
    bool has_max = false;
    for (const auto& attribute : item.second) {
      const Location at = location_of(attribute.first, source);
      const std::string name = key_text(attribute.first);
      set_attribute(parameter, name, attribute.second, at);
      written.note("parameters." + path + "." + name, at);
      has_min |= name == "min";
      has_max |= name == "max";
    }
    if (!has_min || !has_max) {
      throw ConfigError(where, "parameters." + path, "needs both min and max");
    }
    add(parameter);
  }
}

void ParametersParser::set_attribute(OptimizedParameter& parameter, const std::string& attribute,
                                     const YAML::Node& node, const Location& where) const {
  const std::string key = "parameters." + parameter.spec.name + "." + attribute;
  if (attribute == "min" || attribute == "max") {
    const FieldSpec as_number{key, Kind::real, 0.0, {}, {}, {}, "", ""};
    const double v =
        std::get<double>(validated(as_number, value_from_yaml(as_number, node, where), where));
    (attribute == "min" ? parameter.spec.min : parameter.spec.max) = v;
  } else if (attribute == "bits") {
    const FieldSpec as_bits{key, Kind::integer, std::int64_t{16}, Bound{1}, Bound{32}, {}, "", ""};
    parameter.spec.bits = static_cast<int>(
        std::get<std::int64_t>(validated(as_bits, value_from_yaml(as_bits, node, where), where)));
  } else {
    throw ConfigError(where, key, "unknown key (expected min, max or bits)");
  }
}

void ParametersParser::add(const OptimizedParameter& parameter) {
  if (!(parameter.spec.min < parameter.spec.max)) {
    throw ConfigError(parameter.where, "parameters." + parameter.spec.name,
                      "min must be below max");
  }
  const FieldSpec& field = *schema_.find(parameter.spec.name);
  // The whole interval must be values the key accepts, or a candidate could be invalid.
  check_bounds(field, parameter.spec.min, parameter.where);
  check_bounds(field, parameter.spec.max, parameter.where);
  for (auto& existing : parameters_) {
    if (existing.spec.name == parameter.spec.name) {
      existing = parameter;
      return;
    }
  }
  parameters_.push_back(parameter);
}

void ParametersParser::apply_override(const std::string& rest, const YAML::Node& node,
                                      const Location& where) {
  const auto dot = rest.rfind('.');
  if (dot == std::string::npos) {
    throw ConfigError(where, "parameters." + rest,
                      "override a parameter as parameters.<key>.min|max|bits=value");
  }
  const std::string path = rest.substr(0, dot);
  optimizable_field(path, where);
  OptimizedParameter parameter{ParameterSpec{path, 0.0, 1.0, 16}, where};
  bool existed = false;
  for (const auto& existing : parameters_) {
    if (existing.spec.name == path) {
      parameter = existing;
      parameter.where = where;
      existed = true;
    }
  }
  const std::string attribute = rest.substr(dot + 1);
  if (!existed) {
    // A new entry, as in a file, needs both bounds: it waits for the other overrides.
    OptimizedParameter& pending = pending_[path];
    pending.spec.name = path;
    pending.where = where;
    set_attribute(pending, attribute, node, where);
    pending_bounds_[path].insert(attribute);
    if (pending_bounds_[path].count("min") == 1 && pending_bounds_[path].count("max") == 1) {
      add(pending);
      pending_.erase(path);
      pending_bounds_.erase(path);
    }
    return;
  }
  set_attribute(parameter, attribute, node, where);
  add(parameter);
}

void ParametersParser::refuse_unfinished() const {
  for (const auto& [path, parameter] : pending_) {
    const bool has_min = pending_bounds_.at(path).count("min") == 1;
    throw ConfigError(parameter.where, "parameters." + path,
                      "needs both min and max, as an entry of the parameters section does "
                      "(add parameters." +
                          path + (has_min ? ".max" : ".min") + "=...)");
  }
}

}  // namespace evocpg::config

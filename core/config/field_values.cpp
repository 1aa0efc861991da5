#include "core/config/field_values.hpp"

#include <cmath>
#include <cstdint>
#include <exception>
#include <variant>

#include "core/config/config_error.hpp"

namespace evocpg::config {

namespace {

// A quoted scalar, or one tagged a string: yaml-cpp resolves neither to a number for us.
bool is_quoted(const YAML::Node& node) {
  return node.Tag() == "!" || node.Tag() == "tag:yaml.org,2002:str";
}

}  // namespace

std::string kind_name(const FieldSpec& field) {
  switch (field.kind) {
    case Kind::boolean:
      return "true or false";
    case Kind::integer:
      return "an integer";
    case Kind::real:
      return "a number";
    case Kind::text:
      return "a string";
    case Kind::choice: {
      std::string list;
      for (const auto& c : field.choices) list += (list.empty() ? "" : ", ") + c;
      return "one of " + list;
    }
  }
  return "a value";
}

void check_bounds(const FieldSpec& field, double v, const Location& where) {
  if (field.min && (v < field.min->value || (!field.min->inclusive && v == field.min->value))) {
    throw ConfigError(where, field.path,
                      "out of range: " + to_text(Value{v}) + " must be " +
                          (field.min->inclusive ? ">= " : "> ") + to_text(Value{field.min->value}));
  }
  if (field.max && (v > field.max->value || (!field.max->inclusive && v == field.max->value))) {
    throw ConfigError(where, field.path,
                      "out of range: " + to_text(Value{v}) + " must be " +
                          (field.max->inclusive ? "<= " : "< ") + to_text(Value{field.max->value}));
  }
}

Value validated(const FieldSpec& field, const Value& value, const Location& where) {
  if (std::holds_alternative<std::monostate>(value)) {
    if (!std::holds_alternative<std::monostate>(field.default_value)) {
      throw ConfigError(where, field.path, "must not be null; expected " + kind_name(field));
    }
    return value;
  }
  switch (field.kind) {
    case Kind::boolean:
      if (!std::holds_alternative<bool>(value)) break;
      return value;
    case Kind::integer: {
      std::int64_t v = 0;
      if (const auto* i = std::get_if<std::int64_t>(&value)) {
        v = *i;
      } else if (const auto* d = std::get_if<double>(&value);
                 d && std::isfinite(*d) && std::floor(*d) == *d && std::fabs(*d) < 9e15) {
        v = static_cast<std::int64_t>(*d);
      } else {
        break;
      }
      check_bounds(field, static_cast<double>(v), where);
      return Value{v};
    }
    case Kind::real: {
      double v = 0.0;
      if (const auto* d = std::get_if<double>(&value)) {
        v = *d;
      } else if (const auto* i = std::get_if<std::int64_t>(&value)) {
        v = static_cast<double>(*i);
      } else {
        break;
      }
      if (!std::isfinite(v)) throw ConfigError(where, field.path, "must be a finite number");
      check_bounds(field, v, where);
      return Value{v};
    }
    case Kind::text: {
      const auto* s = std::get_if<std::string>(&value);
      if (!s) break;
      if (const auto problem = utf8_error(*s)) {
        throw ConfigError(where, field.path, "not valid UTF-8 text: " + *problem);
      }
      return value;
    }
    case Kind::choice: {
      const auto* s = std::get_if<std::string>(&value);
      if (!s) break;
      for (const auto& c : field.choices) {
        if (c == *s) return value;
      }
      throw ConfigError(where, field.path, shown(value) + " is not " + kind_name(field));
    }
  }
  throw ConfigError(where, field.path,
                    "wrong type: expected " + kind_name(field) + ", got " + shown(value));
}

Value value_from_yaml(const FieldSpec& field, const YAML::Node& node, const Location& where) {
  if (node.IsNull()) return std::monostate{};
  if (!node.IsScalar()) {
    throw ConfigError(
        where, field.path,
        "wrong type: expected " + kind_name(field) + ", got a " + (node.IsMap() ? "map" : "list"));
  }
  const std::string& scalar = node.Scalar();
  if (is_quoted(node) || field.kind == Kind::text || field.kind == Kind::choice) {
    return scalar;
  }
  if (field.kind == Kind::boolean) {
    if (scalar == "true" || scalar == "True" || scalar == "TRUE") return true;
    if (scalar == "false" || scalar == "False" || scalar == "FALSE") return false;
    return scalar;
  }
  try {
    std::size_t used = 0;
    const long long i = std::stoll(scalar, &used);
    if (used == scalar.size()) return static_cast<std::int64_t>(i);
  } catch (const std::exception&) {
  }
  try {
    return node.as<double>();
  } catch (const YAML::Exception&) {
    return scalar;
  }
}

}  // namespace evocpg::config

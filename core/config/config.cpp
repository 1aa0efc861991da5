#include "core/config/config.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

#include "core/config/config_error.hpp"
#include "core/config/count_limit.hpp"
#include "core/config/yaml_documents.hpp"
#include "core/config/yaml_key_path.hpp"

namespace evocpg::config {

namespace {

// A config is a page of keys; anything larger is not one (and /dev/zero never ends).
constexpr std::uintmax_t kMaxConfigBytes = 1 << 20;

Location location_of(const YAML::Node& node, const std::string& source) {
  const YAML::Mark mark = node.Mark();
  return {source, mark.line + 1, mark.column + 1};
}

// A quoted scalar, or one tagged a string: yaml-cpp resolves neither to a number for us.
bool is_quoted(const YAML::Node& node) {
  return node.Tag() == "!" || node.Tag() == "tag:yaml.org,2002:str";
}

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

// Checks a value already of a C++ type against its field (type, range, choices); used for
// values from YAML and for values set by the optimiser alike.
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

// The C++ value a YAML scalar spells, typed by what the field expects so that, e.g., a
// quoted "1.5" is a string and not a number.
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

std::string join(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

}  // namespace

// The first tab (0-based line and column) in the indentation of the lines up to `last_line`:
// yaml-cpp reports one as whatever it makes of the line ("illegal map value").
std::optional<std::pair<int, int>> indenting_tab(const std::string& text, int last_line) {
  int line = 0;
  std::size_t start = 0;
  while (start <= text.size() && line <= last_line) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    for (std::size_t i = start; i < end && (text[i] == ' ' || text[i] == '\t'); ++i) {
      if (text[i] == '\t') return std::pair{line, static_cast<int>(i - start)};
    }
    start = end + 1;
    ++line;
  }
  return std::nullopt;
}

class ConfigLoader {
 public:
  explicit ConfigLoader(Config& config) : config_(config) {}

  void load_document(const std::string& text, const std::string& source) {
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::DeepRecursion& e) {
      // yaml-cpp's own message for this is "bad file".
      throw ConfigError({source, e.mark.line + 1, e.mark.column + 1},
                        key_path_at_syntax_error(text),
                        "lists or mappings nested too deeply (the parser stops at depth " +
                            std::to_string(e.depth()) + ")");
    } catch (const YAML::ParserException& e) {
      if (const auto tab = indenting_tab(text, e.mark.line)) {
        throw ConfigError({source, tab->first + 1, tab->second + 1}, "",
                          "a tab in the indentation; YAML indents with spaces only");
      }
      throw ConfigError({source, e.mark.line + 1, e.mark.column + 1},
                        key_path_at_syntax_error(text), e.msg);
    }
    if (const auto second = second_document_start(text)) {
      throw ConfigError({source, second->line + 1, second->column + 1}, "",
                        "a second YAML document starts here; a config is one document");
    }
    if (root.IsNull()) {
      throw ConfigError({source, 0, 0}, "",
                        "a config must be a mapping of keys; this one is empty");
    }
    if (!root.IsMap()) {
      throw ConfigError(location_of(root, source), "",
                        std::string("a config must be a mapping of keys, not a ") +
                            (root.IsSequence() ? "list" : "single value"));
    }
    visit_map(root, "", source);
    // After the values, which are named by their key when they are not UTF-8: what is left
    // is a comment or a key.
    refuse_text_that_is_not_utf8(text, source);
  }

  static void refuse_text_that_is_not_utf8(const std::string& text, const std::string& source) {
    std::size_t line_start = 0;
    for (int line = 1; line_start < text.size(); ++line) {
      const std::size_t end = std::min(text.find('\n', line_start), text.size());
      if (const auto problem =
              utf8_error(std::string_view(text).substr(line_start, end - line_start))) {
        throw ConfigError({source, line, 1}, "", "not valid UTF-8 text: " + *problem);
      }
      line_start = end + 1;
    }
  }

  void apply_override(const std::string& assignment) {
    const Location where{"command line", 0, 0};
    // Before YAML reads it: yaml-cpp takes a leading 0xFF 0xFE for a UTF-16 byte order mark.
    if (const auto problem = utf8_error(assignment)) {
      throw ConfigError(where, shown_text(assignment.substr(0, assignment.find('='))),
                        "not valid UTF-8 text: " + *problem);
    }
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw ConfigError(where, assignment, "an override must look like key=value");
    }
    apply_assignment(assignment.substr(0, eq), assignment.substr(eq + 1), where);
  }

  // What an override `key=text` does, wherever the assignment was written.
  void apply_assignment(const std::string& key, const std::string& text, const Location& where) {
    YAML::Node node;
    try {
      node = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
      throw ConfigError(where, key, "cannot parse value \"" + shown_text(text) + "\": " + e.msg);
    }
    if (second_document_start(text)) {
      throw ConfigError(where, key,
                        "the value \"" + shown_text(text) + "\" holds a second YAML document");
    }
    const std::string prefix = "parameters.";
    if (key.compare(0, prefix.size(), prefix) == 0) {
      override_parameter(key.substr(prefix.size()), node, where);
      return;
    }
    const FieldSpec* field = config_.schema_->find(key);
    if (!field) throw unknown_key(key, where);
    set(*field, value_from_yaml(*field, node, where), where);
  }

 private:
  // `path` less `prefix` is what the schema is asked about: an entry of `parameters:` names a
  // key of the schema.
  ConfigError unknown_key(const std::string& path, const Location& where,
                          const std::string& prefix = "") const {
    const std::vector<std::string> hints =
        prefix.empty() ? config_.schema_->suggestions(path, {"parameters", "sweep"})
                       : config_.schema_->suggestions(path.substr(prefix.size()));
    std::string hint;
    for (std::size_t i = 0; i < hints.size(); ++i) {
      hint += (i == 0                  ? ""
               : i + 1 == hints.size() ? " or "
                                       : ", ") +
              ("'" + prefix + hints[i] + "'");
    }
    return ConfigError(where, path,
                       "unknown key" + (hint.empty() ? "" : " (did you mean " + hint + "?)"));
  }

  void set(const FieldSpec& field, const Value& value, const Location& where) {
    config_.values_[field.path] = {validated(field, value, where), where};
  }

  // yaml-cpp keeps every entry of a mapping, a repeated key too, and `cpg.tau` beside
  // `cpg: {tau}` is the same key twice: each key path may be written once per document.
  void note_written(const std::string& path, const Location& where) {
    const auto [first, inserted] = written_.emplace(path, where);
    if (!inserted) {
      throw ConfigError(where, path, "duplicate key (also at " + describe(first->second) + ")");
    }
  }

  static std::string key_text(const YAML::Node& key) { return key.IsScalar() ? key.Scalar() : ""; }

  void visit_map(const YAML::Node& map, const std::string& prefix, const std::string& source) {
    for (const auto& item : map) {
      const Location where = location_of(item.first, source);
      if (!item.first.IsScalar()) throw ConfigError(where, prefix, "keys must be plain names");
      const std::string key = item.first.Scalar();
      const std::string path = join(prefix, key);
      note_written(path, where);
      if (prefix.empty() && key == "parameters") {
        parse_parameters(item.second, source);
        continue;
      }
      if (prefix.empty() && key == "sweep") {
        parse_sweep(item.second, source);
        continue;
      }
      if (const FieldSpec* field = config_.schema_->find(path)) {
        set(*field, value_from_yaml(*field, item.second, where), where);
      } else if (config_.schema_->is_section(path)) {
        if (!item.second.IsMap()) {
          throw ConfigError(where, path, "is a section: expected a map of keys");
        }
        visit_map(item.second, path, source);
      } else {
        throw unknown_key(path, where);
      }
    }
  }

  // Values stay YAML text here; each is validated when the sweep is expanded, as an
  // assignment located at its own line.
  std::vector<SweepAxis> parse_sweep_axes(const YAML::Node& section, const std::string& key,
                                          const std::string& source) {
    if (!section.IsMap()) {
      throw ConfigError(location_of(section, source), key,
                        "expected a map from config keys to lists of values");
    }
    std::vector<SweepAxis> axes;
    for (const auto& item : section) {
      const Location where = location_of(item.first, source);
      SweepAxis axis{key_text(item.first), {}, where};
      note_written(key + "." + axis.path, where);
      if (!item.second.IsSequence() || item.second.size() == 0) {
        throw ConfigError(where, key + "." + axis.path, "expected a non-empty list of values");
      }
      for (const auto& value : item.second) {
        if (!value.IsScalar()) {
          throw ConfigError(location_of(value, source), key + "." + axis.path,
                            "each value must be a single value, not a list or map");
        }
        YAML::Emitter out;
        out << value;
        axis.values.push_back({out.c_str(), value.Scalar(), location_of(value, source)});
      }
      axes.push_back(std::move(axis));
    }
    return axes;
  }

  void parse_sweep(const YAML::Node& section, const std::string& source) {
    const Location at = location_of(section, source);
    if (!section.IsMap()) throw ConfigError(at, "sweep", "expected a map with grid and/or zip");
    std::map<std::string, Location> swept;
    for (const auto& item : section) {
      const std::string kind = key_text(item.first);
      const Location where = location_of(item.first, source);
      if (kind != "grid" && kind != "zip") {
        throw ConfigError(where, "sweep." + kind, "unknown key (expected grid or zip)");
      }
      note_written("sweep." + kind, where);
      std::vector<SweepAxis> axes = parse_sweep_axes(item.second, "sweep." + kind, source);
      for (const auto& axis : axes) {
        if (const auto [first, inserted] = swept.emplace(axis.path, axis.where); !inserted) {
          throw ConfigError(
              axis.where, "sweep." + kind + "." + axis.path,
              "swept twice, in grid and zip (also at " + describe(first->second) + ")");
        }
        if (kind == "zip" && axis.values.size() != axes.front().values.size()) {
          throw ConfigError(
              axis.where, "sweep.zip." + axis.path,
              "zipped lists must have one length: " + std::to_string(axis.values.size()) +
                  " values here, " + std::to_string(axes.front().values.size()) + " in " +
                  axes.front().path);
        }
      }
      (kind == "grid" ? config_.sweep_.grid : config_.sweep_.zip) = std::move(axes);
    }
    if (config_.sweep_.empty()) throw ConfigError(at, "sweep", "sweeps nothing");
  }

  const FieldSpec& optimizable_field(const std::string& path, const Location& where) const {
    const FieldSpec* field = config_.schema_->find(path);
    if (!field) throw unknown_key("parameters." + path, where, "parameters.");
    if (field->kind != Kind::real) {
      throw ConfigError(
          where, "parameters." + path,
          "only real-valued keys can be optimised, and " + path + " is " + kind_name(*field));
    }
    return *field;
  }

  void parse_parameters(const YAML::Node& section, const std::string& source) {
    if (section.IsNull()) return;
    if (!section.IsMap()) {
      throw ConfigError(location_of(section, source), "parameters",
                        "expected a map from config keys to {min, max, bits}");
    }
    for (const auto& item : section) {
      const Location where = location_of(item.first, source);
      const std::string path = key_text(item.first);
      optimizable_field(path, where);
      note_written("parameters." + path, where);
      if (!item.second.IsMap()) {
        throw ConfigError(where, "parameters." + path, "expected a map with min, max and bits");
      }
      OptimizedParameter parameter{path, 0.0, 0.0, 16, where};
      bool has_min = false;
      bool has_max = false;
      for (const auto& attribute : item.second) {
        const Location at = location_of(attribute.first, source);
        const std::string name = key_text(attribute.first);
        set_parameter_attribute(parameter, name, attribute.second, at);
        note_written("parameters." + path + "." + name, at);
        has_min |= name == "min";
        has_max |= name == "max";
      }
      if (!has_min || !has_max) {
        throw ConfigError(where, "parameters." + path, "needs both min and max");
      }
      add_parameter(parameter);
    }
  }

  void set_parameter_attribute(OptimizedParameter& parameter, const std::string& attribute,
                               const YAML::Node& node, const Location& where) {
    const std::string key = "parameters." + parameter.path + "." + attribute;
    if (attribute == "min" || attribute == "max") {
      const FieldSpec as_number{key, Kind::real, 0.0, {}, {}, {}, "", ""};
      const double v =
          std::get<double>(validated(as_number, value_from_yaml(as_number, node, where), where));
      (attribute == "min" ? parameter.min : parameter.max) = v;
    } else if (attribute == "bits") {
      const FieldSpec as_bits{key, Kind::integer, std::int64_t{16}, Bound{1}, Bound{32}, {}, "",
                              ""};
      parameter.bits = static_cast<int>(
          std::get<std::int64_t>(validated(as_bits, value_from_yaml(as_bits, node, where), where)));
    } else {
      throw ConfigError(where, key, "unknown key (expected min, max or bits)");
    }
  }

  void add_parameter(const OptimizedParameter& parameter) {
    if (!(parameter.min < parameter.max)) {
      throw ConfigError(parameter.where, "parameters." + parameter.path, "min must be below max");
    }
    const FieldSpec& field = *config_.schema_->find(parameter.path);
    // The whole interval must be values the key accepts, or a candidate could be invalid.
    check_bounds(field, parameter.min, parameter.where);
    check_bounds(field, parameter.max, parameter.where);
    for (auto& existing : config_.parameters_) {
      if (existing.path == parameter.path) {
        existing = parameter;
        return;
      }
    }
    config_.parameters_.push_back(parameter);
  }

  void override_parameter(const std::string& rest, const YAML::Node& node, const Location& where) {
    const auto dot = rest.rfind('.');
    if (dot == std::string::npos) {
      throw ConfigError(where, "parameters." + rest,
                        "override a parameter as parameters.<key>.min|max|bits=value");
    }
    const std::string path = rest.substr(0, dot);
    optimizable_field(path, where);
    OptimizedParameter parameter{path, 0.0, 1.0, 16, where};
    bool existed = false;
    for (const auto& existing : config_.parameters_) {
      if (existing.path == path) {
        parameter = existing;
        parameter.where = where;
        existed = true;
      }
    }
    const std::string attribute = rest.substr(dot + 1);
    if (!existed) {
      // A new entry, as in a file, needs both bounds: it waits for the other overrides.
      OptimizedParameter& pending = pending_[path];
      pending.path = path;
      pending.where = where;
      set_parameter_attribute(pending, attribute, node, where);
      pending_bounds_[path].insert(attribute);
      if (pending_bounds_[path].count("min") == 1 && pending_bounds_[path].count("max") == 1) {
        add_parameter(pending);
        pending_.erase(path);
        pending_bounds_.erase(path);
      }
      return;
    }
    set_parameter_attribute(parameter, attribute, node, where);
    add_parameter(parameter);
  }

 public:
  // After the last override: an entry the overrides began must have both bounds, as in a file.
  void refuse_unfinished_parameters() const {
    for (const auto& [path, parameter] : pending_) {
      const bool has_min = pending_bounds_.at(path).count("min") == 1;
      throw ConfigError(parameter.where, "parameters." + path,
                        "needs both min and max, as an entry of the parameters section does "
                        "(add parameters." +
                            path + (has_min ? ".max" : ".min") + "=...)");
    }
  }

 private:
  Config& config_;
  std::map<std::string, Location> written_;  // key paths of the document, where first written
  // Entries begun by overrides, not yet with both bounds, and the attributes they were given.
  std::map<std::string, OptimizedParameter> pending_;
  std::map<std::string, std::set<std::string>> pending_bounds_;
};

Config::Config(const Schema& schema) : schema_(&schema) {
  for (const auto& field : schema.fields()) {
    values_[field.path] = {field.default_value, Location{"default", 0, 0}};
  }
}

Config Config::defaults(const Schema& schema) {
  return Config(schema);
}

Config Config::parse(const std::string& yaml_text, const std::string& source_name,
                     const std::vector<std::string>& overrides, const Schema& schema) {
  Config config(schema);
  config.source_ = source_name;
  ConfigLoader loader(config);
  loader.load_document(yaml_text, source_name);
  for (const auto& assignment : overrides) loader.apply_override(assignment);
  loader.refuse_unfinished_parameters();
  check_count_limits(config);
  return config;
}

namespace {

// The text of a config file: a regular file (a directory, a FIFO or a device is refused
// before it is opened, so nothing blocks or reads forever) of at most kMaxConfigBytes.
std::string read_config_file(const std::filesystem::path& file) {
  const Location at{file.string(), 0, 0};
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(file, error);
  if (!std::filesystem::exists(status)) throw ConfigError(at, "", "cannot open config file");
  if (std::filesystem::is_directory(status)) {
    throw ConfigError(at, "", "is a directory; a config is a YAML file");
  }
  if (!std::filesystem::is_regular_file(status)) {
    throw ConfigError(at, "", "is not a regular file; a config is a YAML file");
  }
  const std::string too_large = "larger than " + std::to_string(kMaxConfigBytes >> 20) +
                                " MiB; a config is a YAML file of keys";
  if (std::filesystem::file_size(file, error) > kMaxConfigBytes)
    throw ConfigError(at, "", too_large);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(at, "", "cannot open config file");
  std::string text(kMaxConfigBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw ConfigError(at, "", "cannot read config file");
  text.resize(static_cast<std::size_t>(in.gcount()));
  // It may have grown since its size was read.
  if (text.size() > kMaxConfigBytes) throw ConfigError(at, "", too_large);
  return text;
}

}  // namespace

Config Config::load(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                    const Schema& schema) {
  Config config = parse(read_config_file(file), file.string(), overrides, schema);
  config.base_dir_ = file.parent_path();
  return config;
}

const Value& Config::value(std::string_view path) const {
  const auto it = values_.find(path);
  if (it == values_.end()) {
    throw std::logic_error("config key '" + std::string(path) + "' is not in the schema");
  }
  return it->second.value;
}

const Location& Config::where(std::string_view path) const {
  value(path);
  return values_.find(path)->second.where;
}

double Config::real(std::string_view path) const {
  return std::get<double>(value(path));
}

std::optional<double> Config::optional_real(std::string_view path) const {
  const Value& v = value(path);
  if (std::holds_alternative<std::monostate>(v)) return std::nullopt;
  return std::get<double>(v);
}

std::int64_t Config::integer(std::string_view path) const {
  return std::get<std::int64_t>(value(path));
}

bool Config::boolean(std::string_view path) const {
  return std::get<bool>(value(path));
}

const std::string& Config::text(std::string_view path) const {
  return std::get<std::string>(value(path));
}

Config Config::without_sweep() const {
  Config copy = *this;
  copy.sweep_ = {};
  return copy;
}

Config Config::with_grid_axes(std::vector<SweepAxis> axes) const {
  Config copy = *this;
  for (SweepAxis& axis : axes) {
    for (const auto* swept : {&copy.sweep_.grid, &copy.sweep_.zip}) {
      for (const SweepAxis& other : *swept) {
        if (other.path == axis.path) {
          throw ConfigError(axis.where, axis.path,
                            "swept twice (also at " + describe(other.where) + ")");
        }
      }
    }
    copy.sweep_.grid.push_back(std::move(axis));
  }
  return copy;
}

Config Config::with_assignment(std::string_view key, const std::string& yaml_value,
                               const Location& where) const {
  Config copy = *this;
  ConfigLoader loader(copy);
  loader.apply_assignment(std::string(key), yaml_value, where);
  loader.refuse_unfinished_parameters();
  return copy;
}

Config Config::with_value(std::string_view path, const Value& value) const {
  const FieldSpec* field = schema_->find(path);
  const Location where{"optimised parameter", 0, 0};
  if (!field) throw ConfigError(where, std::string(path), "unknown key");
  Config copy = *this;
  copy.values_[field->path] = {validated(*field, value, where), where};
  return copy;
}

std::filesystem::path Config::existing_file(std::string_view path) const {
  const std::filesystem::path given = text(path);
  const Location& at = where(path);
  // A path written in a file is relative to that file; one from the command line to the
  // working directory.
  std::filesystem::path resolved = given;
  if (given.is_relative() && at.source != "command line" && at.source != "default") {
    resolved = std::filesystem::path(at.source).parent_path() / given;
  }
  if (!std::filesystem::is_regular_file(resolved)) {
    throw ConfigError(at, std::string(path), "file not found: " + resolved.string());
  }
  return resolved;
}

std::string Config::canonical() const {
  std::ostringstream out;
  for (const auto& [path, entry] : values_) {
    const FieldSpec* field = schema_->find(path);
    if (field && !field->affects_results) continue;
    if (field && !field->hashed_at_default &&
        to_text(entry.value) == to_text(field->default_value)) {
      continue;
    }
    out << path << ": " << to_text(entry.value) << '\n';
  }
  for (const auto& p : parameters_) {
    out << "parameters." << p.path << ": [" << to_text(Value{p.min}) << ", "
        << to_text(Value{p.max}) << ", " << p.bits << "]\n";
  }
  return out.str();
}

std::string Config::hash() const {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a 64
  for (const unsigned char c : canonical()) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  std::ostringstream out;
  out << std::hex;
  out.width(16);
  out.fill('0');
  out << h;
  return out.str();
}

namespace {

// Dotted keys as a tree, so the effective config prints as the nested YAML a user writes.
struct YamlTree {
  std::map<std::string, YamlTree> children;
  std::optional<Value> leaf;
};

void emit_entries(YAML::Emitter& out, const YamlTree& tree) {
  for (const auto& [key, child] : tree.children) {
    out << YAML::Key << key << YAML::Value;
    if (!child.leaf) {
      out << YAML::BeginMap;
      emit_entries(out, child);
      out << YAML::EndMap;
    } else if (const auto* s = std::get_if<std::string>(&*child.leaf)) {
      out << YAML::DoubleQuoted << *s;
    } else if (const auto* b = std::get_if<bool>(&*child.leaf)) {
      out << *b;
    } else if (std::holds_alternative<std::monostate>(*child.leaf)) {
      out << YAML::Null;
    } else {
      out << to_text(*child.leaf);  // numbers exactly as they read back
    }
  }
}

}  // namespace

std::string Config::to_yaml() const {
  return shown_keys_yaml([](std::string_view) { return true; });
}

std::string Config::shown_yaml(const std::function<bool(std::string_view path)>& shown) const {
  std::string text = shown_keys_yaml(shown);
  const auto axes = [&text](const std::string& kind, const std::vector<SweepAxis>& listed) {
    if (listed.empty()) return;
    text += "  " + kind + ":\n";
    for (const SweepAxis& axis : listed) {
      text += "    " + axis.path + ":\n";
      for (const SweepValue& value : axis.values) text += "      - " + value.yaml + "\n";
    }
  };
  if (!sweep_.empty()) {
    text += "sweep:\n";
    axes("grid", sweep_.grid);
    axes("zip", sweep_.zip);
  }
  return text;
}

std::string Config::shown_keys_yaml(const std::function<bool(std::string_view path)>& shown) const {
  YamlTree root;
  for (const auto& [path, entry] : values_) {
    if (!shown(path)) continue;
    YamlTree* node = &root;
    std::stringstream split(path);
    for (std::string part; std::getline(split, part, '.');) node = &node->children[part];
    node->leaf = entry.value;
  }
  YAML::Emitter out;
  out << YAML::BeginMap;
  emit_entries(out, root);
  if (!parameters_.empty()) {
    out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
    for (const auto& p : parameters_) {
      out << YAML::Key << p.path << YAML::Value << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "min" << YAML::Value << to_text(Value{p.min});
      out << YAML::Key << "max" << YAML::Value << to_text(Value{p.max});
      out << YAML::Key << "bits" << YAML::Value << p.bits;
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace evocpg::config

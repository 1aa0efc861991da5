#include "core/config/config.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

#include "core/config/config_error.hpp"
#include "core/config/count_limit.hpp"
#include "core/config/field_values.hpp"
#include "core/config/parameters.hpp"
#include "core/config/sweep_section.hpp"
#include "core/config/unknown_key.hpp"
#include "core/config/written_keys.hpp"
#include "core/config/yaml_documents.hpp"
#include "core/config/yaml_key_path.hpp"
#include "core/config/yaml_nodes.hpp"

namespace evocpg::config {

namespace {

// A config is a page of keys; anything larger is not one (and /dev/zero never ends).
constexpr std::uintmax_t kMaxConfigBytes = 1 << 20;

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
  explicit ConfigLoader(Config& config)
      : config_(config), parameters_(*config.schema_, config.parameters_) {}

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
      parameters_.apply_override(key.substr(prefix.size()), node, where);
      return;
    }
    const FieldSpec* field = config_.schema_->find(key);
    if (!field) throw unknown_key(*config_.schema_, key, where);
    set(*field, value_from_yaml(*field, node, where), where);
  }

  // After the last override: an entry the overrides began must have both bounds, as in a file.
  void refuse_unfinished_parameters() const { parameters_.refuse_unfinished(); }

 private:
  void set(const FieldSpec& field, const Value& value, const Location& where) {
    config_.values_[field.path] = {validated(field, value, where), where};
  }

  void visit_map(const YAML::Node& map, const std::string& prefix, const std::string& source) {
    for (const auto& item : map) {
      const Location where = location_of(item.first, source);
      if (!item.first.IsScalar()) throw ConfigError(where, prefix, "keys must be plain names");
      const std::string key = item.first.Scalar();
      const std::string path = join(prefix, key);
      written_.note(path, where);
      if (prefix.empty() && key == "parameters") {
        parameters_.parse_section(item.second, source, written_);
        continue;
      }
      if (prefix.empty() && key == "sweep") {
        config_.sweep_ = parse_sweep_section(item.second, source, written_);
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
        throw unknown_key(*config_.schema_, path, where);
      }
    }
  }

 private:
  Config& config_;
  WrittenKeys written_;
  ParametersParser parameters_;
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
    out << "parameters." << p.spec.name << ": [" << to_text(Value{p.spec.min}) << ", "
        << to_text(Value{p.spec.max}) << ", " << p.spec.bits << "]\n";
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
      out << YAML::Key << p.spec.name << YAML::Value << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "min" << YAML::Value << to_text(Value{p.spec.min});
      out << YAML::Key << "max" << YAML::Value << to_text(Value{p.spec.max});
      out << YAML::Key << "bits" << YAML::Value << p.spec.bits;
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace evocpg::config

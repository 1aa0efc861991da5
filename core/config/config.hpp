#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/config/optimized_parameter.hpp"
#include "core/config/schema.hpp"
#include "core/config/sweep.hpp"
#include "core/config/value.hpp"

namespace evocpg::config {

// The effective configuration: the schema's defaults, overlaid by a YAML file, overlaid by
// `key=value` overrides, every value validated against the schema. Immutable once built;
// with_value() returns a modified copy (that is how optimised parameters are applied).
class Config {
 public:
  // Throws ConfigError naming file, line and key for anything the schema does not allow.
  // `schema` is the program's (evocpg_schema() for evocpg) and must outlive the config.
  static Config load(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                     const Schema& schema);
  static Config parse(const std::string& yaml_text, const std::string& source_name,
                      const std::vector<std::string>& overrides, const Schema& schema);
  static Config defaults(const Schema& schema);

  double real(std::string_view path) const;
  std::optional<double> optional_real(std::string_view path) const;  // nullopt for null
  std::int64_t integer(std::string_view path) const;
  bool boolean(std::string_view path) const;
  const std::string& text(std::string_view path) const;
  const Value& value(std::string_view path) const;
  const Location& where(std::string_view path) const;

  const Schema& schema() const { return *schema_; }
  const std::vector<OptimizedParameter>& parameters() const { return parameters_; }
  // The file (or source name) the config was read from; relative paths in it resolve
  // against its directory.
  const std::string& source() const { return source_; }
  // The `sweep:` section (empty for a config of one run); expand it with expand_sweep().
  const Sweep& sweep() const { return sweep_; }
  Config without_sweep() const;
  // A copy whose sweep grid has `axes` after its own (innermost); ConfigError at an axis
  // whose key the sweep already sweeps.
  Config with_grid_axes(std::vector<SweepAxis> axes) const;

  // A copy with `path` set to `value`, validated like a value in a file.
  Config with_value(std::string_view path, const Value& value) const;
  // A copy with `key` set as an override `key=yaml_value` would set it (parameters.* too),
  // errors located at `where`. The counts the schema bounds are not checked (a value may
  // only be valid beside the next assignment): check_count_limits() the result.
  Config with_assignment(std::string_view key, const std::string& yaml_value,
                         const Location& where) const;

  // A file path held by key `path`, resolved against the directory of the config file that
  // set it; throws ConfigError (missing file) when it does not exist.
  std::filesystem::path existing_file(std::string_view path) const;

  // Sorted `key: value` lines of everything that can change a result; equal for equal
  // configs whatever their files looked like.
  std::string canonical() const;
  std::string hash() const;     // 16 hex digits of FNV-1a over canonical()
  std::string to_yaml() const;  // the effective config, nested, every key present
  // The config as `evocpg config show` prints it: to_yaml() of the keys `shown` keeps, then
  // the `sweep:` section, so that the text read back is the same config.
  std::string shown_yaml(const std::function<bool(std::string_view path)>& shown) const;

 private:
  struct Entry {
    Value value;
    Location where;
  };
  explicit Config(const Schema& schema);
  std::string shown_keys_yaml(const std::function<bool(std::string_view path)>& shown) const;

  const Schema* schema_;
  std::map<std::string, Entry, std::less<>> values_;
  std::vector<OptimizedParameter> parameters_;
  Sweep sweep_;
  std::string source_;
  std::filesystem::path base_dir_;
  friend class ConfigLoader;
};

}  // namespace evocpg::config

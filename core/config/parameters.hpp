#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/config/optimized_parameter.hpp"
#include "core/config/schema.hpp"
#include "core/config/written_keys.hpp"

namespace YAML {
class Node;
}

namespace evocpg::config {

// The `parameters:` section and the `parameters.<key>.<min|max|bits>=value` overrides, read
// into `parameters`: each entry a real-valued key of `schema` over an interval min < max
// that the key accepts throughout, with 1 to 32 bits (16 if not given). An entry given again
// replaces the earlier one in its place. Every error is a ConfigError naming the line and the
// key (parameters.<key> or parameters.<key>.<attribute>).
class ParametersParser {
 public:
  ParametersParser(const Schema& schema, std::vector<OptimizedParameter>& parameters)
      : schema_(schema), parameters_(parameters) {}

  // The section as read from `source`, each key path noted in `written`; a null section
  // declares nothing.
  void parse_section(const YAML::Node& section, const std::string& source, WrittenKeys& written);
  // The override `parameters.<rest>=node` written at `where`. An entry it begins waits for
  // both bounds, which the next overrides may give.
  void apply_override(const std::string& rest, const YAML::Node& node, const Location& where);
  // After the last override: an entry the overrides began must have both bounds, as in a file.
  void refuse_unfinished() const;

 private:
  const FieldSpec& optimizable_field(const std::string& path, const Location& where) const;
  void set_attribute(OptimizedParameter& parameter, const std::string& attribute,
                     const YAML::Node& node, const Location& where) const;
  void add(const OptimizedParameter& parameter);

  const Schema& schema_;
  std::vector<OptimizedParameter>& parameters_;
  // Entries begun by overrides, not yet with both bounds, and the attributes they were given.
  std::map<std::string, OptimizedParameter> pending_;
  std::map<std::string, std::set<std::string>> pending_bounds_;
};

}  // namespace evocpg::config

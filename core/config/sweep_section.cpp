#include "core/config/sweep_section.hpp"

#include <map>
#include <utility>
#include <vector>

#include "core/config/config_error.hpp"
#include "core/config/yaml_nodes.hpp"

namespace evocpg::config {

namespace {

// The axes of `sweep.grid` or `sweep.zip` (`key`), each value kept as re-parseable YAML.
std::vector<SweepAxis> parse_sweep_axes(const YAML::Node& section, const std::string& key,
                                        const std::string& source, WrittenKeys& written) {
  if (!section.IsMap()) {
    throw ConfigError(location_of(section, source), key,
                      "expected a map from config keys to lists of values");
  }
  std::vector<SweepAxis> axes;
  for (const auto& item : section) {
    const Location where = location_of(item.first, source);
    SweepAxis axis{key_text(item.first), {}, where};
    written.note(key + "." + axis.path, where);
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

}  // namespace

Sweep parse_sweep_section(const YAML::Node& section, const std::string& source,
                          WrittenKeys& written) {
  const Location at = location_of(section, source);
  if (!section.IsMap()) throw ConfigError(at, "sweep", "expected a map with grid and/or zip");
  Sweep sweep;
  std::map<std::string, Location> swept;
  for (const auto& item : section) {
    const std::string kind = key_text(item.first);
    const Location where = location_of(item.first, source);
    if (kind != "grid" && kind != "zip") {
      throw ConfigError(where, "sweep." + kind, "unknown key (expected grid or zip)");
    }
    written.note("sweep." + kind, where);
    std::vector<SweepAxis> axes = parse_sweep_axes(item.second, "sweep." + kind, source, written);
    for (const auto& axis : axes) {
      if (const auto [first, inserted] = swept.emplace(axis.path, axis.where); !inserted) {
        throw ConfigError(axis.where, "sweep." + kind + "." + axis.path,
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
    (kind == "grid" ? sweep.grid : sweep.zip) = std::move(axes);
  }
  if (sweep.empty()) throw ConfigError(at, "sweep", "sweeps nothing");
  return sweep;
}

}  // namespace evocpg::config

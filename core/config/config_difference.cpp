#include "core/config/config_difference.hpp"

#include <map>
#include <sstream>

namespace evocpg::config {

namespace {

// canonical()'s lines, `key: value`, by key.
std::map<std::string, std::string> canonical_values(const Config& config) {
  std::map<std::string, std::string> values;
  std::istringstream lines(config.canonical());
  for (std::string line; std::getline(lines, line);) {
    const std::size_t colon = line.find(": ");
    if (colon != std::string::npos) values[line.substr(0, colon)] = line.substr(colon + 2);
  }
  return values;
}

}  // namespace

std::vector<ConfigDifference> differences(const Config& before, const Config& after) {
  const std::map<std::string, std::string> a = canonical_values(before);
  const std::map<std::string, std::string> b = canonical_values(after);
  std::map<std::string, ConfigDifference> differing;
  for (const auto& [key, value] : a) {
    const auto other = b.find(key);
    const std::string after_value = other == b.end() ? absent_value : other->second;
    if (after_value != value) differing[key] = {key, value, after_value};
  }
  for (const auto& [key, value] : b) {
    if (!a.count(key)) differing[key] = {key, absent_value, value};
  }
  std::vector<ConfigDifference> listed;
  for (auto& [key, difference] : differing) listed.push_back(std::move(difference));
  return listed;
}

std::string describe(const std::vector<ConfigDifference>& differences,
                     const std::string& before_name, const std::string& after_name) {
  std::string text;
  for (const ConfigDifference& d : differences) {
    text += "\n  " + d.key + ": " + d.before + " in " + before_name + ", " + d.after + " in " +
            after_name;
  }
  return text;
}

}  // namespace evocpg::config

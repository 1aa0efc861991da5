#include "core/config/schema.hpp"

#include <algorithm>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

namespace evocpg::config {

namespace {

// Insertions, deletions, substitutions and transpositions of neighbours (optimal string
// alignment): `tua` is one edit from `tau`, as a typist makes it, and two from `u0`.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

std::string_view last_part(std::string_view path) {
  const std::size_t dot = path.rfind('.');
  return dot == std::string_view::npos ? path : path.substr(dot + 1);
}

// More would bury the likely one.
constexpr std::size_t kMostSuggestions = 3;

}  // namespace

Schema::Schema(std::vector<FieldSpec> fields, std::vector<CountLimit> count_limits)
    : fields_(std::move(fields)), count_limits_(std::move(count_limits)) {
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (fields_[i].path == fields_[j].path) {
        throw std::logic_error("config key " + fields_[i].path + " declared twice");
      }
    }
  }
}

const FieldSpec* Schema::find(std::string_view path) const {
  for (const auto& field : fields_) {
    if (field.path == path) return &field;
  }
  return nullptr;
}

bool Schema::is_section(std::string_view prefix) const {
  return std::any_of(fields_.begin(), fields_.end(), [&](const FieldSpec& f) {
    return f.path.size() > prefix.size() && f.path.compare(0, prefix.size(), prefix) == 0 &&
           f.path[prefix.size()] == '.';
  });
}

std::vector<std::string> Schema::suggestions(std::string_view path,
                                             const std::vector<std::string>& more_sections) const {
  // Keys and sections in the order they were declared (the paper's sections first).
  std::vector<std::string> names;
  std::set<std::string, std::less<>> seen{std::string(path)};
  const auto add = [&](std::string name) {
    if (seen.insert(name).second) names.push_back(std::move(name));
  };
  for (const FieldSpec& field : fields_) {
    for (std::size_t dot = field.path.find('.'); dot != std::string::npos;
         dot = field.path.find('.', dot + 1)) {
      add(field.path.substr(0, dot));
    }
    add(field.path);
  }
  for (const std::string& section : more_sections) add(section);
  const auto at_most_a_few = [](std::vector<std::string> chosen) {
    if (chosen.size() > kMostSuggestions) chosen.resize(kMostSuggestions);
    return chosen;
  };

  // Each name's distance from what was written, once; the closest names are those at the
  // fewest edits.
  std::vector<std::size_t> distances;
  for (const std::string& name : names) distances.push_back(edit_distance(path, name));
  const std::size_t fewest = distances.empty()
                                 ? std::numeric_limits<std::size_t>::max()
                                 : *std::min_element(distances.begin(), distances.end());
  const auto closest = [&] {
    std::vector<std::string> chosen;
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (distances[i] == fewest) chosen.push_back(names[i]);
    }
    return at_most_a_few(std::move(chosen));
  };

  // A typo: at most two edits, and no more than a third of what was written.
  if (fewest <= 2 && fewest * 3 <= path.size()) return closest();

  // The right name in the wrong place.
  const std::string_view leaf = last_part(path);
  std::vector<std::string> elsewhere;
  for (const std::string& name : names) {
    if (last_part(name) == leaf) elsewhere.push_back(name);
  }
  if (!elsewhere.empty()) return at_most_a_few(std::move(elsewhere));

  // A hint that needs more edits than a third of the key is noise.
  if (fewest * 3 > path.size()) return {};
  return closest();
}

}  // namespace evocpg::config

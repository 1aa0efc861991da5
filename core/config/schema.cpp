#include "core/config/schema.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>

namespace evocpg::config {

namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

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

std::string Schema::closest(std::string_view path) const {
  std::string best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const auto& field : fields_) {
    const std::size_t d = edit_distance(path, field.path);
    if (d < best_distance) {
      best_distance = d;
      best = field.path;
    }
  }
  // A hint that needs more edits than a third of the key is noise.
  return best_distance * 3 <= path.size() ? best : std::string{};
}

}  // namespace evocpg::config

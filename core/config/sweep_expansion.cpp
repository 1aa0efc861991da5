#include "core/config/sweep_expansion.hpp"

#include "core/config/count_limit.hpp"

namespace evocpg::config {

std::vector<std::string> swept_paths(const Sweep& sweep) {
  std::vector<std::string> paths;
  for (const auto& axis : sweep.grid) paths.push_back(axis.path);
  for (const auto& axis : sweep.zip) paths.push_back(axis.path);
  return paths;
}

std::vector<SweepPoint> expand_sweep(const Config& base) {
  const Sweep& sweep = base.sweep();
  std::vector<SweepPoint> points{{{}, base.without_sweep()}};
  auto extend = [&points](const std::vector<const SweepAxis*>& axes, std::size_t count) {
    std::vector<SweepPoint> next;
    next.reserve(points.size() * count);
    for (const auto& point : points) {
      for (std::size_t i = 0; i < count; ++i) {
        SweepPoint extended = point;
        for (const SweepAxis* axis : axes) {
          const SweepValue& value = axis->values[i];
          extended.config = extended.config.with_assignment(axis->path, value.yaml, value.where);
          extended.assignments.emplace_back(axis->path, value.text);
        }
        next.push_back(std::move(extended));
      }
    }
    points = std::move(next);
  };
  for (const auto& axis : sweep.grid) extend({&axis}, axis.values.size());
  if (!sweep.zip.empty()) {
    std::vector<const SweepAxis*> zipped;
    for (const auto& axis : sweep.zip) zipped.push_back(&axis);
    extend(zipped, sweep.zip.front().values.size());
  }
  for (const auto& point : points) check_count_limits(point.config);
  return points;
}

}  // namespace evocpg::config

#include "experiments/paper/walk_cache.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <fstream>
#include <iterator>

#include "core/store/store_checksums.hpp"
#include "experiments/atomic_file.hpp"

namespace evocpg::paper {

namespace {

// Every draw of the scenario, each value in hexadecimal floating point: every bit of it, so
// that a draw that moved at all moves the key.
std::string scenario_text(const Scenario& s) {
  std::string text;
  auto out = std::back_inserter(text);
  fmt::format_to(out, "engine {}", s.engine ? static_cast<int>(*s.engine) : -1);
  for (const sim::Push& push : s.pushes) {
    fmt::format_to(out, " push {:a} {:a} {:a} {:a} {:a}", push.time, push.impulse, push.duration,
                   push.direction.x(), push.direction.y());
  }
  fmt::format_to(out, " slope {:a} {:a} friction {}", s.slope, s.slope_direction,
                 s.friction ? fmt::format("{:a}", *s.friction) : "-");
  fmt::format_to(out, " mass {:a}", fmt::join(s.model.link_mass_scale, " "));
  fmt::format_to(out, " effort {:a} servo {:a} delay {} fsr {:a} {}", s.model.effort_scale,
                 s.servo_gain_scale, s.control_delay, s.fsr.noise, s.fsr.seed);
  for (const auto& side : s.fsr.bias) fmt::format_to(out, " {:a}", fmt::join(side, " "));
  text += '\n';
  return text;
}

}  // namespace

std::string walk_key(const config::Config& walked, std::span<const double> values,
                     std::span<const Scenario> scenarios) {
  store::RowChecksum digest;
  digest.add_bytes(walked.canonical());
  digest.add_bytes(fmt::format("values {:a}\n", fmt::join(values, " ")));
  for (const Scenario& scenario : scenarios) digest.add_bytes(scenario_text(scenario));
  return digest.hex();
}

std::optional<nlohmann::json> read_cached_walks(const std::filesystem::path& file,
                                                const std::string& key, std::size_t count) {
  if (!std::filesystem::exists(file)) return std::nullopt;
  std::ifstream in(file);
  // A file of another layout (or a torn one) is walked again, not refused: it is a cache.
  const nlohmann::json saved = nlohmann::json::parse(in, nullptr, false);
  if (!saved.is_object() || !saved.contains("key") || !saved.contains("outcomes")) {
    return std::nullopt;
  }
  if (saved.at("key") != key || saved.at("outcomes").size() != count) return std::nullopt;
  return saved.at("outcomes");
}

void write_cached_walks(const std::filesystem::path& file, const std::string& key,
                        const nlohmann::json& outcomes) {
  std::filesystem::create_directories(file.parent_path());
  write_file_atomically(file, nlohmann::json{{"key", key}, {"outcomes", outcomes}}.dump() + "\n");
}

}  // namespace evocpg::paper

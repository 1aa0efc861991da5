#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>

#include "core/config/config.hpp"
#include "objectives/scenarios.hpp"

// The walks `experiment robust` keeps in DIR/robust/walks/, so that an interrupted experiment
// walks nothing twice. A file's name says which controller and set it holds; its key says
// what the walks were of, so that a rerun into the same DIR with other seeds, other Fig. 8
// gains or another scenario distribution walks what changed again.
namespace evocpg::paper {

// A digest of everything a controller's walks through `scenarios` depend on: the walked
// config's canonical text (engine, feedback gains, walk duration, every key that changes a
// result), the controller's values bit for bit, and every scenario's draws.
std::string walk_key(const config::Config& walked, std::span<const double> values,
                     std::span<const Scenario> scenarios);

// The outcomes `file` holds, when it was written under `key` with `count` of them; nullopt
// when there is no such file, or it holds the walks of something else.
std::optional<nlohmann::json> read_cached_walks(const std::filesystem::path& file,
                                                const std::string& key, std::size_t count);
// Writes `outcomes` (an array) as `file` under `key`, atomically.
void write_cached_walks(const std::filesystem::path& file, const std::string& key,
                        const nlohmann::json& outcomes);

}  // namespace evocpg::paper

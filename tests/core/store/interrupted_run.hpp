#pragma once

#include <filesystem>

#include "core/config/config.hpp"

namespace evocpg::testing {

// A run of `config` into a new store in `directory`, through the generation loop and the store
// `evocpg run` uses (a local evaluator on one thread), stopped once `generations` are
// committed: the store a run interrupted there leaves ("finished" when the optimiser is done
// by then).
void run_interrupted(const std::filesystem::path& directory, const config::Config& config,
                     int generations);

}  // namespace evocpg::testing

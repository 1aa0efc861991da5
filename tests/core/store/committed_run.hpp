#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "core/config/config.hpp"
#include "core/store/run_store.hpp"

namespace evocpg::testing {

// A run written straight through the store's interface, with values a test can predict: what
// a reader of the store must give back. Generation g holds `candidates` evaluations; candidate
// i has fitness g + i / 4 (the last one of each generation failed, with a penalty), and the
// best after generation g is 1 / (g + 1).
store::GenerationRecord committed_generation(int generation, std::size_t candidates);
// The run record after `generations` of them: the best is the last generation's.
store::RunSummary committed_summary(int generations, std::size_t candidates,
                                    const std::string& status);
// The config the run is begun with: De Jong's sphere, read from text.
config::Config committed_config();

// Commits generations 0 .. generations - 1 to a new store in `directory` and, when `finish`,
// marks the run finished; the store is closed on return.
void commit_run(const std::filesystem::path& directory, int generations, std::size_t candidates,
                bool finish = true);

}  // namespace evocpg::testing

#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

namespace evocpg::testing {

// Every committed generation of the run in `directory` (optimiser state and evaluations
// included) without what may differ between machines and evaluators: which worker computed
// a result, and wall times (the generation's, the evaluation's, metrics named wall_time*).
// Equal for two runs exactly when their results are bit-identical.
nlohmann::json run_history(const std::filesystem::path& directory);

// Committed generations of the run in `directory`; 0 while it has no readable store (not
// yet, or being created).
int committed_generations(const std::filesystem::path& directory);

// Polls `condition` until it holds or `limit` passes: a store offers nothing to wait on.
bool eventually(const std::function<bool()>& condition, std::chrono::milliseconds limit);

// `evocpg show --json` of the run, as the store gives it.
nlohmann::json run_summary(const std::filesystem::path& directory);

}  // namespace evocpg::testing

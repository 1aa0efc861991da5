#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

namespace evocpg::testing {

// Every committed generation of the run in `directory` (optimiser state and evaluations
// included) without what may differ between machines and evaluators: which worker computed
// a result, and wall times (the generation's, the evaluation's, metrics named wall_time*).
// Equal for two runs exactly when their results are bit-identical. The optimiser's state
// after each generation is optimizer_states(): a store keeps only the last one.
nlohmann::json run_history(const std::filesystem::path& directory);

// The optimiser's state after each committed generation of the run in `directory`, computed
// again as the run computed it: the optimiser the stored config makes, asked for each
// generation's batch and told the stored fitnesses, its state saved and read back as a store
// reads it. Evaluations are never repeated. Throws std::runtime_error when a batch differs
// from the stored candidates or a state from the one the store holds (the last generation's,
// or every generation's in a store of schema 3 or older). The states the store holds (null for
// the others) when this program cannot make the run's objective (a program of one's own
// registers its objective, and its config keys, in itself only).
std::vector<nlohmann::json> optimizer_states(const std::filesystem::path& directory);

// Committed generations of the run in `directory`; 0 while it has no readable store (not
// yet, or being created).
int committed_generations(const std::filesystem::path& directory);

// Polls `condition` until it holds or `limit` passes: a store offers nothing to wait on.
bool eventually(const std::function<bool()>& condition, std::chrono::milliseconds limit);

// `evocpg show --json` of the run, as the store gives it.
nlohmann::json run_summary(const std::filesystem::path& directory);

}  // namespace evocpg::testing

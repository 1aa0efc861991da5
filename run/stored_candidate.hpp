#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/eval/evaluator.hpp"

namespace evocpg {

// Which evaluation of a run to stand for the run: by default the best solution the run ended
// with, else the best of generation `generation`, or that generation's candidate `candidate`.
struct CandidateChoice {
  std::optional<int> generation;
  std::optional<std::size_t> candidate;  // needs a generation
};

// An evaluation a run committed: where it is and what it gave, with the task that gives it
// again (the values and the seed the run evaluated them with).
struct StoredCandidate {
  int generation = 0;
  std::size_t index = 0;
  std::vector<double> values;
  Evaluation stored;
  // The task that evaluates it again, seeded as the run seeded it.
  Task task(const config::Config& config) const;
};

// A run directory's stored config, read as the file it came from would be (relative paths
// resolve as they did), with `overrides` applied like a file's. Throws BadStoreError when the
// directory holds no intact run.
config::Config stored_config(const std::filesystem::path& run_directory,
                             const std::vector<std::string>& overrides);

// The evaluation `choice` names in the run's history, read whole and verified as export reads
// it. Throws UsageError for a generation or candidate the run does not have.
StoredCandidate find_stored_candidate(const std::filesystem::path& run_directory,
                                      const config::Config& config, const CandidateChoice& choice);

// `config` with the candidate's values in place of its own: what the run evaluated, as a
// config that eval and trace read like a file's.
config::Config with_candidate(const config::Config& config, const StoredCandidate& candidate);

}  // namespace evocpg

#include "run/stored_candidate.hpp"

#include <fmt/format.h>

#include "core/eval/seeding.hpp"
#include "core/store/run_reader.hpp"
#include "objectives/problem.hpp"
#include "run/evocpg_schema.hpp"
#include "run/usage_error.hpp"

namespace evocpg {

Task StoredCandidate::task(const config::Config& config) const {
  // The seed the generation loop gave it.
  const auto run_seed = static_cast<std::uint64_t>(config.integer("seed"));
  return {index, values, derive_seed(run_seed, static_cast<std::uint64_t>(generation), index),
          generation, -1};
}

config::Config stored_config(const std::filesystem::path& run_directory,
                             const std::vector<std::string>& overrides) {
  const store::RecentContents contents =
      store::read_recent_generations(run_directory, 0, store::StoredValues::checksummed);
  return config::Config::parse(contents.head.run.config_yaml, contents.head.run.config_source,
                               overrides, evocpg_schema());
}

namespace {

bool better(double a, double b, bool minimize) {
  return minimize ? a < b : a > b;
}

StoredCandidate candidate_of(const store::EvaluationRecord& e) {
  return {e.generation, e.index, e.values, e.result.evaluation};
}

}  // namespace

StoredCandidate find_stored_candidate(const std::filesystem::path& run_directory,
                                      const config::Config& config, const CandidateChoice& choice) {
  const bool minimize = make_problem(config).minimize;
  std::optional<StoredCandidate> found;
  std::optional<StoredCandidate> best_evaluated;  // in case the run's best is no evaluation
  int generations = 0;
  store::read_run_snapshot(run_directory, [&](const store::sqlite::Database& database) {
    found.reset();
    best_evaluated.reset();
    const store::StoreHead head = store::verify_store(
        database, store::FileCheck::quick, [&](const store::GenerationRecord& g) {
          // A later generation's best replaces an earlier one's.
          if (!choice.generation && found && found->values != g.best_values) found.reset();
          if (choice.generation && g.generation != *choice.generation) return;
          for (const store::EvaluationRecord& e : g.evaluations) {
            if (choice.candidate) {
              if (e.index == *choice.candidate) found = candidate_of(e);
              continue;
            }
            if (!best_evaluated ||
                better(e.result.evaluation.fitness, best_evaluated->stored.fitness, minimize)) {
              best_evaluated = candidate_of(e);
            }
            // The run's best is the first evaluation of the values it ended with.
            if (!choice.generation && !found && e.values == g.best_values) found = candidate_of(e);
          }
        });
    generations = head.summary.generations;
  });
  if (choice.generation && (*choice.generation < 0 || *choice.generation >= generations)) {
    throw UsageError(fmt::format("{}: --generation {}: the run has generations 0 to {}",
                                 run_directory.string(), *choice.generation, generations - 1));
  }
  if (choice.candidate && !found) {
    throw UsageError(fmt::format("{}: generation {} has no candidate {}", run_directory.string(),
                                 *choice.generation, *choice.candidate));
  }
  if (choice.candidate) return *found;
  if (choice.generation) return *best_evaluated;
  if (!found && !best_evaluated) {
    throw UsageError(run_directory.string() + ": the run has no evaluation yet");
  }
  return found ? *found : *best_evaluated;
}

config::Config with_candidate(const config::Config& config, const StoredCandidate& candidate) {
  const Problem problem = make_problem(config);
  if (problem.config_paths.size() != candidate.values.size()) {
    throw UsageError(fmt::format("objective {} searches a space of its own, not config keys",
                                 config.text("objective")));
  }
  config::Config with = config;
  for (std::size_t i = 0; i < candidate.values.size(); ++i) {
    with = with.with_value(problem.config_paths[i], config::Value{candidate.values[i]});
  }
  return with;
}

}  // namespace evocpg

#pragma once

#include <filesystem>
#include <string>

#include "core/config/config.hpp"
#include "core/store/run_store.hpp"
#include "experiments/run/evaluator_provider.hpp"

namespace evocpg {

// One run of the generation loop into `store` as the commands run it: the header line,
// progress on stderr, the result on stdout. `label` names what is run (a config file, a
// run directory).
store::RunSummary execute_run(const config::Config& config, const std::string& label,
                              const std::filesystem::path& directory, store::RunStore& store,
                              const EvaluatorProvider& evaluators);

// 130 for an interrupted run, else 0.
int exit_status_of(const store::RunSummary& summary);

}  // namespace evocpg

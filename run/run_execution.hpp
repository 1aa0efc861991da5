#pragma once

#include <filesystem>
#include <string>

#include "core/config/config.hpp"
#include "core/eval/cancellation.hpp"
#include "core/store/run_store.hpp"
#include "run/evaluator_provider.hpp"
#include "run/generation_loop.hpp"

namespace evocpg {

// How a run that shares the process with other runs (the concurrent points of a sweep, the
// seeds of an experiment) is run: its progress lines carry its name and are never redrawn in
// place, it stops on `stop`, and `observer` (if any) follows its generations.
struct SharedRun {
  std::string name;
  const Cancellation& stop;
  GenerationObserver* observer = nullptr;
};

// One run of the generation loop into `store` as the commands run it: the header line,
// progress on stderr, the result on stdout, each line written whole. `label` names what is
// run (a config file, a run directory). Alone, it stops on the stop signal.
store::RunSummary execute_run(const config::Config& config, const std::string& label,
                              const std::filesystem::path& directory, store::RunStore& store,
                              const EvaluatorProvider& evaluators,
                              const SharedRun* shared = nullptr);

// 130 for an interrupted run, else 0.
int exit_status_of(const store::RunSummary& summary);

}  // namespace evocpg

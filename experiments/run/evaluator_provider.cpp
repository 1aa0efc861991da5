#include "experiments/run/evaluator_provider.hpp"

#include <cstdlib>
#include <filesystem>

#include "core/eval/local_evaluator.hpp"
#include "experiments/usage_error.hpp"
#ifdef EVOCPG_WITH_DDS
#include "core/dist/dds_evaluator.hpp"
#include "core/dist/local_worker_processes.hpp"
#else
namespace evocpg::dist {
// Never made in a build without DDS; complete so that the provider can own a null one.
class LocalWorkerProcesses {};
}  // namespace evocpg::dist
#endif

namespace evocpg {

EvaluatorProvider::EvaluatorProvider(const config::Config& config, int jobs)
    : jobs_(jobs >= 0 ? jobs : static_cast<int>(config.integer("evaluator.jobs"))) {
  if (config.text("evaluator.kind") == "local") return;
#ifdef EVOCPG_WITH_DDS
  const dist::DdsEvaluatorOptions options = dist::DdsEvaluatorOptions::from_config(config);
  const int spawn = static_cast<int>(config.integer("evaluator.spawn"));
  if (spawn > 0) {
    // The children find the master through the same Cyclone configuration.
    if (!options.dds_config.empty()) setenv("CYCLONEDDS_URI", options.dds_config.c_str(), 1);
    spawned_ = std::make_unique<dist::LocalWorkerProcesses>(
        std::filesystem::read_symlink("/proc/self/exe"),
        std::vector<std::string>{"worker", "--domain", std::to_string(options.domain)}, spawn);
  }
#else
  throw UsageError("evaluator.kind=" + config.text("evaluator.kind") +
                   ": this evocpg was built without Cyclone DDS (install cyclonedds-dev)");
#endif
}

EvaluatorProvider::~EvaluatorProvider() = default;

std::unique_ptr<Evaluator> EvaluatorProvider::make(const config::Config& config,
                                                   const Problem& problem) const {
  if (config.text("evaluator.kind") == "local") {
    return std::make_unique<LocalEvaluator>(*problem.objective, jobs_);
  }
#ifdef EVOCPG_WITH_DDS
  return std::make_unique<dist::DdsEvaluator>(config, problem.objective->failure_fitness(),
                                              dist::DdsEvaluatorOptions::from_config(config));
#else
  throw UsageError("evaluator.kind=" + config.text("evaluator.kind") +
                   ": this evocpg was built without Cyclone DDS (install cyclonedds-dev)");
#endif
}

}  // namespace evocpg

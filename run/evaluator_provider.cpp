#include "run/evaluator_provider.hpp"

#include <algorithm>
#include <filesystem>

#include "core/eval/local_evaluator.hpp"
#include "core/eval/part_evaluator.hpp"
#include "run/evaluator_settings.hpp"
#include "run/usage_error.hpp"
#ifdef EVOCPG_WITH_DDS
#include "core/dds/dds_evaluator.hpp"
#include "core/dds/local_worker_processes.hpp"
#include "core/dds/security_check.hpp"
#else
namespace evocpg::dds {
// Never made in a build without DDS; complete so that the provider can own a null one.
class LocalWorkerProcesses {};
}  // namespace evocpg::dds
#endif

namespace evocpg {

#ifdef EVOCPG_WITH_DDS
namespace {

// The master's identity, and the workers' it spawns: refused here, naming the file, rather
// than as a pool or a worker that fails to start.
void check_security(const dds::DdsPoolSettings& options, int spawn) {
  if (options.security.empty()) return;
  dds::check_security_files(dds::security_files(options.security, dds::SecurityRole::master),
                            options.domain);
  if (spawn == 0) return;
  dds::check_security_files(dds::security_files(options.security, dds::SecurityRole::worker),
                            options.domain);
}

// The children find the master through the same Cyclone configuration.
std::vector<std::string> worker_arguments(const config::Config& config,
                                          const dds::DdsPoolSettings& options) {
  std::vector<std::string> arguments{"worker", "--domain", std::to_string(options.domain)};
  if (!config.text("evaluator.dds_config").empty()) {
    arguments.insert(
        arguments.end(),
        {"--dds-config",
         std::filesystem::absolute(config.existing_file("evaluator.dds_config")).string()});
  }
  if (!options.security.empty()) {
    arguments.insert(arguments.end(), {"--security", options.security.string()});
  }
  return arguments;
}

}  // namespace
#else
namespace {

UsageError built_without_dds(const config::Config& config) {
  return UsageError("evaluator.kind=" + config.text("evaluator.kind") +
                    ": this evocpg was built without Cyclone DDS (install cyclonedds-dev)");
}

}  // namespace
#endif

EvaluatorProvider::EvaluatorProvider(const config::Config& config, int jobs) {
  const EvaluatorSettings settings = evaluator_settings(config);
  jobs_ = jobs >= 0 ? jobs : settings.jobs;
  if (settings.kind == "local") {
    threads_ = std::make_shared<EvaluationThreads>(jobs_);
    capacity_ = threads_->size();
    return;
  }
#ifdef EVOCPG_WITH_DDS
  const dds::DdsEvaluatorOptions options{settings.dds, nullptr, {}};
  capacity_ = std::max(settings.spawn, options.min_workers);
  check_security(options, settings.spawn);
  pool_ = std::make_shared<dds::DdsPool>(options);
  if (settings.spawn > 0) {
    spawned_ = std::make_unique<dds::LocalWorkerProcesses>(
        std::filesystem::read_symlink("/proc/self/exe"), worker_arguments(config, options),
        settings.spawn);
  }
#else
  throw built_without_dds(config);
#endif
}

EvaluatorProvider::~EvaluatorProvider() = default;

void EvaluatorProvider::check(const config::Config& config) {
  const EvaluatorSettings settings = evaluator_settings(config);
  if (settings.kind == "local") return;
#ifdef EVOCPG_WITH_DDS
  check_security(settings.dds, settings.spawn);
#else
  throw built_without_dds(config);
#endif
}

std::unique_ptr<Evaluator> EvaluatorProvider::make(const config::Config& config,
                                                   const Problem& problem) const {
  const EvaluatorSettings settings = evaluator_settings(config);
  std::unique_ptr<Evaluator> evaluator = make_whole(config, settings, problem);
  if (problem.objective->parts() > 1 && settings.split_parts) {
    return std::make_unique<PartEvaluator>(std::move(evaluator), *problem.objective);
  }
  return evaluator;
}

std::unique_ptr<Evaluator> EvaluatorProvider::make_whole(const config::Config& config,
                                                         const EvaluatorSettings& settings,
                                                         const Problem& problem) const {
  if (settings.kind == "local") {
    // No shared threads when the first run's config asked for DDS.
    if (threads_) return std::make_unique<LocalEvaluator>(*problem.objective, threads_);
    return std::make_unique<LocalEvaluator>(*problem.objective, jobs_);
  }
#ifdef EVOCPG_WITH_DDS
  dds::DdsEvaluatorOptions options{settings.dds, problem.objective.get(), {}};
  // A run on another domain, configuration or lease than the first has a pool of its own.
  return std::make_unique<dds::DdsEvaluator>(config, problem.objective->failure_fitness(), options,
                                             pool_ && pool_->serves(options) ? pool_ : nullptr);
#else
  throw built_without_dds(config);
#endif
}

}  // namespace evocpg

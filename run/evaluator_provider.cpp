#include "run/evaluator_provider.hpp"

#include <algorithm>
#include <filesystem>

#include "core/config/key_declarations.hpp"
#include "core/eval/local_evaluator.hpp"
#include "core/eval/part_evaluator.hpp"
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

std::vector<config::FieldSpec> evaluator_keys() {
  using namespace config::declare;
  return {
      presentation(choice("evaluator.kind", "local", {"local", "dds"},
                          "Where candidates are evaluated: this process, or `evocpg worker` "
                          "processes over Cyclone DDS.")),
      presentation(integer("evaluator.jobs", 0, at_least(0), at_most(1024),
                           "Worker threads of the local evaluator; 0 means every core.")),
      presentation(integer("evaluator.domain", 0, at_least(0), at_most(230),
                           "DDS domain id of the master and its workers.")),
      presentation(text("evaluator.dds_config", "",
                        "Cyclone DDS XML configuration file, used instead of CYCLONEDDS_URI (as a "
                        "worker's --dds-config is); empty: CYCLONEDDS_URI.")),
      presentation(text("evaluator.security", "",
                        "Security directory made by `evocpg security init`: DDS Security with "
                        "its master identity (only workers of its CA join; every topic "
                        "encrypted) and, for evaluator.spawn, its worker identity. Empty: "
                        "none.")),
      presentation(integer("evaluator.min_workers", 1, at_least(1), at_most(10000),
                           "DDS workers to wait for before the first generation.")),
      presentation(real("evaluator.discovery_timeout", 30.0, at_least(0), at_most(kOneDay), "s",
                        "A DDS run whose first generation finds no worker in this time fails, "
                        "naming its domain, Cyclone configuration and what to check (the run "
                        "is kept for evocpg resume); 0 waits for ever.")),
      presentation(integer("evaluator.spawn", 0, at_least(0), at_most(256),
                           "Local `evocpg worker` processes the master starts and stops.")),
      presentation(real("evaluator.lease", 1.0, above(0), at_most(3600), "s",
                        "Liveliness lease of DDS workers: a silent worker's tasks are "
                        "re-queued after it.")),
      presentation(integer("evaluator.max_attempts", 3, at_least(1), at_most(1000),
                           "Distinct DDS workers that had started a task it may be lost on "
                           "before it is FAILED.")),
      presentation(real("evaluator.timeout_factor", 10.0, at_least(1), at_most(1000), "",
                        "A DDS worker is hung after this many times the longest evaluation "
                        "without a result.")),
      presentation(real("evaluator.timeout_min", 2.0, above(0), at_most(kOneDay), "s",
                        "Lower bound of the hung-worker timeout.")),
      presentation(real("evaluator.initial_timeout", 60.0, above(0), at_most(kOneDay), "s",
                        "Hung-worker timeout before any evaluation time has been observed.")),
      presentation(boolean("evaluator.backups", true,
                           "Once a generation has nothing queued, idle DDS workers get second "
                           "copies of tasks that would finish sooner there (each worker's speed "
                           "is its recent median evaluation) or have stalled; the first result "
                           "wins.")),
      presentation(real("evaluator.backup_after", 2.0, at_least(1), at_most(1000), "",
                        "A task has stalled once it has run this many times the median "
                        "evaluation of its generation so far, and two leases.")),
      presentation(boolean("evaluator.split_parts", true,
                           "Hand out each part of a candidate's evaluation (its walk in each "
                           "disturbance scenario, scenarios.count) as a task of its own, and "
                           "combine them in the master; false evaluates a candidate's parts one "
                           "after another in one task. Either gives the same bits.")),
      presentation(real("evaluator.verify", 0.0, at_least(0), at_most(1), "",
                        "Fraction of DDS results computed a second time, on another worker (in "
                        "the master when there is none), chosen from (seed, generation, "
                        "candidate); a worker whose result the master contradicts is "
                        "quarantined for the run and its results of the generation computed "
                        "again.")),
  };
}

#ifdef EVOCPG_WITH_DDS
namespace {

// The master's identity, and the workers' it spawns: refused here, naming the file, rather
// than as a pool or a worker that fails to start.
void check_security(const dds::DdsEvaluatorOptions& options, int spawn) {
  if (options.security.empty()) return;
  dds::check_security_files(dds::security_files(options.security, dds::SecurityRole::master),
                            options.domain);
  if (spawn == 0) return;
  dds::check_security_files(dds::security_files(options.security, dds::SecurityRole::worker),
                            options.domain);
}

// The children find the master through the same Cyclone configuration.
std::vector<std::string> worker_arguments(const config::Config& config,
                                          const dds::DdsEvaluatorOptions& options) {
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

EvaluatorProvider::EvaluatorProvider(const config::Config& config, int jobs)
    : jobs_(jobs >= 0 ? jobs : static_cast<int>(config.integer("evaluator.jobs"))) {
  if (config.text("evaluator.kind") == "local") {
    threads_ = std::make_shared<EvaluationThreads>(jobs_);
    capacity_ = threads_->size();
    return;
  }
#ifdef EVOCPG_WITH_DDS
  const dds::DdsEvaluatorOptions options = dds::DdsEvaluatorOptions::from_config(config);
  const int spawn = static_cast<int>(config.integer("evaluator.spawn"));
  capacity_ = std::max(spawn, options.min_workers);
  check_security(options, spawn);
  pool_ = std::make_shared<dds::DdsPool>(options);
  if (spawn > 0) {
    spawned_ = std::make_unique<dds::LocalWorkerProcesses>(
        std::filesystem::read_symlink("/proc/self/exe"), worker_arguments(config, options), spawn);
  }
#else
  throw built_without_dds(config);
#endif
}

EvaluatorProvider::~EvaluatorProvider() = default;

void EvaluatorProvider::check(const config::Config& config) {
  if (config.text("evaluator.kind") == "local") return;
#ifdef EVOCPG_WITH_DDS
  check_security(dds::DdsEvaluatorOptions::from_config(config),
                 static_cast<int>(config.integer("evaluator.spawn")));
#else
  throw built_without_dds(config);
#endif
}

std::unique_ptr<Evaluator> EvaluatorProvider::make(const config::Config& config,
                                                   const Problem& problem) const {
  std::unique_ptr<Evaluator> evaluator = make_whole(config, problem);
  if (problem.objective->parts() > 1 && config.boolean("evaluator.split_parts")) {
    return std::make_unique<PartEvaluator>(std::move(evaluator), *problem.objective);
  }
  return evaluator;
}

std::unique_ptr<Evaluator> EvaluatorProvider::make_whole(const config::Config& config,
                                                         const Problem& problem) const {
  if (config.text("evaluator.kind") == "local") {
    // No shared threads when the first run's config asked for DDS.
    if (threads_) return std::make_unique<LocalEvaluator>(*problem.objective, threads_);
    return std::make_unique<LocalEvaluator>(*problem.objective, jobs_);
  }
#ifdef EVOCPG_WITH_DDS
  dds::DdsEvaluatorOptions options = dds::DdsEvaluatorOptions::from_config(config);
  options.verifier = problem.objective.get();
  // A run on another domain, configuration or lease than the first has a pool of its own.
  return std::make_unique<dds::DdsEvaluator>(config, problem.objective->failure_fitness(), options,
                                             pool_ && pool_->serves(options) ? pool_ : nullptr);
#else
  throw built_without_dds(config);
#endif
}

}  // namespace evocpg

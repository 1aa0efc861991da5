#pragma once

#include <memory>
#include <vector>

#include "core/config/config.hpp"
#include "core/config/schema.hpp"
#include "core/eval/evaluation_threads.hpp"
#include "core/eval/evaluator.hpp"
#include "objectives/problem.hpp"
#include "run/evaluator_settings.hpp"

namespace evocpg {

namespace dds {
class DdsPool;
class LocalWorkerProcesses;
}  // namespace dds

// Makes the evaluator each run of a command uses, as evaluator.kind says, and owns what the
// runs share, so that the runs of a sweep or an experiment, one after another or at once,
// use one pool: the local evaluator's threads, or one DDS pool (its workers join once for all
// the runs, and count their slots over them) with the local DDS workers evaluator.spawn asks
// for, started once and stopped when this goes away.
class EvaluatorProvider {
 public:
  // `config` is the first run's: its evaluator.* keys apply to every run. `jobs` < 0 means
  // the config's evaluator.jobs.
  EvaluatorProvider(const config::Config& config, int jobs);
  ~EvaluatorProvider();
  // Refuses what the constructor would refuse, without starting anything (evocpg config check).
  static void check(const config::Config& config);
  EvaluatorProvider(const EvaluatorProvider&) = delete;
  EvaluatorProvider& operator=(const EvaluatorProvider&) = delete;

  std::unique_ptr<Evaluator> make(const config::Config& config, const Problem& problem) const;

  // The tasks the pool evaluates at once as far as this process can tell before any run:
  // its threads, or for DDS the workers it spawns or waits for (evaluator.min_workers).
  int capacity() const { return capacity_; }

 private:
  // One task a candidate; make() splits the candidates of an objective of several parts.
  std::unique_ptr<Evaluator> make_whole(const config::Config& config,
                                        const EvaluatorSettings& settings,
                                        const Problem& problem) const;

  int jobs_ = 0;
  int capacity_ = 1;
  std::shared_ptr<EvaluationThreads> threads_;          // the local evaluator's, made on first use
  std::unique_ptr<dds::LocalWorkerProcesses> spawned_;  // only in a build with DDS
  std::shared_ptr<dds::DdsPool> pool_;                  // for the runs whose options it serves
};

}  // namespace evocpg

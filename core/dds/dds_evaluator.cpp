#include "core/dds/dds_evaluator.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <utility>

namespace evocpg::dds {

namespace {

std::shared_ptr<DdsPool> pool_for(std::shared_ptr<DdsPool> pool,
                                  const DdsEvaluatorOptions& options) {
  if (!pool) return std::make_shared<DdsPool>(options);
  if (!pool->serves(options)) {
    throw std::invalid_argument(
        "a run's DDS domain, configuration, security and lease must be those of the pool it "
        "joins");
  }
  return pool;
}

}  // namespace

DdsEvaluator::DdsEvaluator(const config::Config& config, double failure_fitness,
                           DdsEvaluatorOptions options, std::shared_ptr<DdsPool> pool)
    : pool_(pool_for(std::move(pool), options)),
      run_(pool_->open_run(config, failure_fitness, options)),
      domain_(options.domain) {}

DdsEvaluator::~DdsEvaluator() {
  pool_->close_run(run_.id);
}

std::vector<TaskResult> DdsEvaluator::evaluate(const std::vector<Task>& tasks,
                                               const Cancellation& cancellation) {
  return pool_->evaluate(run_.id, tasks, cancellation);
}

BatchStats DdsEvaluator::last_batch_stats() const {
  return pool_->last_batch_stats(run_.id);
}

std::string DdsEvaluator::description() const {
  return fmt::format("dds (domain {}, run {})", domain_, run_.id);
}

int DdsEvaluator::workers() const {
  return run_.workers->load();
}

}  // namespace evocpg::dds

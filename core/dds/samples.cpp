#include "core/dds/samples.hpp"

#include <utility>

namespace evocpg::dds {

namespace {

// Cyclone's generated structs use char* for strings even when only read by dds_write.
char* borrow(const std::string& text) {
  return const_cast<char*>(text.c_str());
}

}  // namespace

ResultMessage::ResultMessage(std::string worker_id, std::string run_id, std::uint64_t task_id,
                             std::uint32_t attempt, const TaskResult& result)
    : worker_id_(std::move(worker_id)),
      run_id_(std::move(run_id)),
      status_(to_string(result.evaluation.status)),
      reason_(result.evaluation.reason) {
  metric_names_.reserve(result.evaluation.metrics.size());
  metrics_.reserve(result.evaluation.metrics.size());
  for (const auto& [name, value] : result.evaluation.metrics) {
    metric_names_.push_back(name);
    metrics_.push_back({borrow(metric_names_.back()), value});
  }
  sample_.worker_id = borrow(worker_id_);
  sample_.run_id = borrow(run_id_);
  sample_.task_id = task_id;
  sample_.attempt = attempt;
  sample_.fitness = result.evaluation.fitness;
  sample_.status = borrow(status_);
  sample_.reason = borrow(reason_);
  sample_.metrics._maximum = static_cast<std::uint32_t>(metrics_.size());
  sample_.metrics._length = static_cast<std::uint32_t>(metrics_.size());
  sample_.metrics._buffer = metrics_.data();
  sample_.metrics._release = false;
  sample_.wall_time_s = result.wall_time_s;
}

TaskResult to_task_result(const evocpg_dds_Result& sample) {
  TaskResult result;
  result.evaluation.fitness = sample.fitness;
  result.evaluation.status = eval_status_from_string(sample.status);
  result.evaluation.reason = sample.reason;
  for (std::uint32_t i = 0; i < sample.metrics._length; ++i) {
    result.evaluation.metrics.emplace(sample.metrics._buffer[i].name,
                                      sample.metrics._buffer[i].value);
  }
  result.wall_time_s = sample.wall_time_s;
  result.worker = sample.worker_id;
  return result;
}

Task to_task(const evocpg_dds_Task& sample) {
  Task task;
  task.values.assign(sample.values._buffer, sample.values._buffer + sample.values._length);
  task.seed = sample.seed;
  task.generation = sample.generation;
  task.part = sample.part;
  return task;
}

}  // namespace evocpg::dds

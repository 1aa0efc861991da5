#include "core/eval/part_evaluator.hpp"

#include <set>

namespace evocpg {

PartEvaluator::PartEvaluator(std::unique_ptr<Evaluator> parts, const Objective& objective)
    : parts_(std::move(parts)), objective_(objective) {}

std::vector<TaskResult> PartEvaluator::evaluate(const std::vector<Task>& tasks,
                                                const Cancellation& cancellation) {
  const auto count = static_cast<std::size_t>(objective_.parts());
  std::vector<Task> part_tasks;
  part_tasks.reserve(tasks.size() * count);
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    for (std::size_t part = 0; part < count; ++part) {
      Task task = tasks[i];
      task.index = i * count + part;
      task.part = static_cast<int>(part);
      part_tasks.push_back(std::move(task));
    }
  }
  const std::vector<TaskResult> part_results = parts_->evaluate(part_tasks, cancellation);

  std::vector<TaskResult> results(tasks.size());
  std::vector<Evaluation> evaluations(count);
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    std::set<std::string> workers;
    for (std::size_t part = 0; part < count; ++part) {
      const TaskResult& result = part_results[i * count + part];
      evaluations[part] = result.evaluation;
      results[i].wall_time_s += result.wall_time_s;
      workers.insert(result.worker);
    }
    results[i].evaluation = objective_.combine(evaluations, tasks[i].generation);
    for (const std::string& worker : workers) {
      results[i].worker += (results[i].worker.empty() ? "" : ",") + worker;
    }
  }
  return results;
}

std::string PartEvaluator::description() const {
  return parts_->description() + ", " + std::to_string(objective_.parts()) + " tasks a candidate";
}

}  // namespace evocpg

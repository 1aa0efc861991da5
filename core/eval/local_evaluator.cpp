#include "core/eval/local_evaluator.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <set>
#include <thread>

namespace evocpg {

TaskResult evaluate_task(const Objective& objective, const Task& task,
                         const Cancellation& cancellation) {
  const auto start = std::chrono::steady_clock::now();
  TaskResult result;
  try {
    result.evaluation = objective.evaluate(task.values, task.seed, cancellation);
    if (std::isnan(result.evaluation.fitness) &&
        result.evaluation.status != EvalStatus::cancelled) {
      result.evaluation = {objective.failure_fitness(), EvalStatus::failed,
                           "the objective returned NaN", result.evaluation.metrics};
    }
  } catch (const Cancelled& e) {
    result.evaluation = {objective.failure_fitness(), EvalStatus::cancelled, e.what(), {}};
  } catch (const std::exception& e) {
    result.evaluation = {objective.failure_fitness(), EvalStatus::failed, e.what(), {}};
  }
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

LocalEvaluator::LocalEvaluator(const Objective& objective, int jobs)
    : objective_(objective),
      jobs_(jobs > 0 ? jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()))) {}

std::vector<TaskResult> LocalEvaluator::evaluate(const std::vector<Task>& tasks,
                                                 const Cancellation& cancellation) {
  std::vector<TaskResult> results(tasks.size());
  // Written by the one thread that took the task, read after every thread is joined.
  std::vector<char> finished(tasks.size(), 0);
  std::atomic<std::size_t> next{0};
  auto work = [&](int thread_id) {
    const std::string name = "local/" + std::to_string(thread_id);
    for (std::size_t i = next++; i < tasks.size() && !cancellation.cancelled(); i = next++) {
      results[i] = evaluate_task(objective_, tasks[i], cancellation);
      results[i].worker = name;
      finished[i] = results[i].evaluation.status != EvalStatus::cancelled ? 1 : 0;
    }
  };
  const int threads = std::min<int>(jobs_, static_cast<int>(tasks.size()));
  if (threads <= 1) {
    work(0);
  } else {
    std::vector<std::jthread> pool;
    pool.reserve(threads);
    for (int t = 0; t < threads; ++t) pool.emplace_back(work, t);
  }  // joins every thread
  if (std::find(finished.begin(), finished.end(), 0) != finished.end()) throw Cancelled();
  BatchStats stats;
  std::set<std::string> threads_seen;
  for (const TaskResult& result : results) {
    stats.evaluation_s += result.wall_time_s;
    threads_seen.insert(result.worker);
  }
  stats.workers_seen = static_cast<int>(threads_seen.size());
  last_stats_ = stats;
  return results;
}

std::string LocalEvaluator::description() const {
  return "local (" + std::to_string(jobs_) + (jobs_ == 1 ? " thread)" : " threads)");
}

}  // namespace evocpg

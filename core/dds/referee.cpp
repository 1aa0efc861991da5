#include "core/dds/referee.hpp"

#include <spdlog/spdlog.h>

#include "core/eval/local_evaluator.hpp"

namespace evocpg::dds {

Referee::Referee(const Objective& objective, Deliver deliver)
    : objective_(objective), deliver_(std::move(deliver)), thread_([this] { work(); }) {}

Referee::~Referee() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
    queue_.clear();
    if (running_) running_->cancel();
  }
  ready_.notify_all();
  thread_.join();
}

void Referee::submit(std::uint64_t task_id, Task task) {
  {
    const std::lock_guard lock(mutex_);
    queue_.emplace_back(task_id, std::move(task));
  }
  ready_.notify_one();
}

void Referee::abandon() {
  const std::lock_guard lock(mutex_);
  queue_.clear();
  if (running_) running_->cancel();
}

void Referee::work() {
  for (;;) {
    std::pair<std::uint64_t, Task> job;
    std::shared_ptr<Cancellation> cancellation = std::make_shared<Cancellation>();
    {
      std::unique_lock lock(mutex_);
      ready_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      job = std::move(queue_.front());
      queue_.pop_front();
      running_ = cancellation;
    }
    TaskResult result = evaluate_task(objective_, job.second, *cancellation);
    {
      const std::lock_guard lock(mutex_);
      running_.reset();
    }
    if (result.evaluation.status == EvalStatus::cancelled) continue;
    try {
      deliver_(job.first, std::move(result));
    } catch (const std::exception& e) {
      // The pool meets a failure of its own at its next DDS call; this thread goes on.
      spdlog::warn("the master's check of task {} could not be delivered: {}", job.first, e.what());
    }
  }
}

}  // namespace evocpg::dds

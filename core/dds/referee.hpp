#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>

#include "core/eval/cancellation.hpp"
#include "core/eval/evaluator.hpp"
#include "core/eval/objective.hpp"

namespace evocpg::dds {

// The master's own evaluations for evaluator.verify: the results no other worker could
// compute a second time, and those two workers disagree on. One thread of the master, the
// oldest task first, so that the pool's driving and receive threads never wait for an
// evaluation; each result goes to `deliver` on that thread.
class Referee {
 public:
  using Deliver = std::function<void(std::uint64_t task_id, TaskResult result)>;

  // `objective` is the run's and must outlive this.
  Referee(const Objective& objective, Deliver deliver);
  // Abandons what is queued or running, and joins the thread.
  ~Referee();
  Referee(const Referee&) = delete;
  Referee& operator=(const Referee&) = delete;

  void submit(std::uint64_t task_id, Task task);
  // The batch was given up: nothing queued runs, and the running evaluation is cancelled.
  void abandon();

 private:
  void work();

  const Objective& objective_;
  Deliver deliver_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::pair<std::uint64_t, Task>> queue_;
  std::shared_ptr<Cancellation> running_;  // of the evaluation in progress
  bool stopping_ = false;
  std::jthread thread_;  // last: it starts once everything else is there
};

}  // namespace evocpg::dds

#pragma once

#include <cstddef>
#include <set>
#include <string>
#include <string_view>

namespace evocpg::dds {

// What the workers that lost one task add up to. Only a worker that had started the task
// counts as an attempt against it: a task still queued behind another, or sent to a worker
// that died before it began, never ran, so losing it says nothing about the task. A task
// that kills or hangs every worker that starts it is given up after `max_attempts`
// distinct such workers.
class TaskLosses {
 public:
  // Records that `worker` lost the task for reason `why`. True when this loss was an
  // attempt against it (the worker had started it).
  bool record(const std::string& worker, bool started, std::string_view why);

  // Distinct workers that lost the task after starting it.
  std::size_t attempts_lost() const { return lost_on_.size(); }
  bool exhausted(int max_attempts) const {
    return static_cast<int>(lost_on_.size()) >= max_attempts;
  }
  // "lost on N workers: W: why; W: why", the reason a given-up task is recorded with.
  std::string failure_reason() const;

 private:
  std::set<std::string> lost_on_;
  std::string losses_;
};

}  // namespace evocpg::dds

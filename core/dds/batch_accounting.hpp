#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/dds/dds_event.hpp"
#include "core/dds/task_scheduler.hpp"
#include "core/eval/evaluator.hpp"

namespace evocpg::dds {

// Where a batch's time went, from the scheduler's events (when each sending left, began and
// was answered), its counts of re-sendings and backups, and the master's own time in sending
// and collecting.
class BatchAccounting {
 public:
  using Clock = std::chrono::steady_clock;

  void start() { *this = BatchAccounting(); }
  void record(const DdsEvent& event);
  void add_dispatch(Clock::duration spent);
  void add_collection(Clock::duration spent);
  BatchStats finish(const std::vector<TaskResult>& results, const BatchCounts& counts);

 private:
  std::map<std::pair<std::uint64_t, std::uint32_t>, Clock::time_point> sent_;
  BatchStats stats_;
};

}  // namespace evocpg::dds

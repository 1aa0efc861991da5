#include "core/dds/batch_accounting.hpp"

namespace evocpg::dds {

namespace {

double seconds(BatchAccounting::Clock::duration duration) {
  return std::chrono::duration<double>(duration).count();
}

}  // namespace

void BatchAccounting::record(const DdsEvent& event) {
  const std::pair key{event.task_id, event.attempt};
  switch (event.kind) {
    case DdsEventKind::task_sent:
    case DdsEventKind::backup_sent:
      sent_[key] = event.time;
      break;
    case DdsEventKind::task_started:
      if (const auto sent = sent_.find(key); sent != sent_.end()) {
        stats_.queueing_s += seconds(event.time - sent->second);
      }
      break;
    default:
      break;
  }
}

void BatchAccounting::add_dispatch(Clock::duration spent) {
  stats_.dispatch_s += seconds(spent);
}

void BatchAccounting::add_collection(Clock::duration spent) {
  stats_.collection_s += seconds(spent);
}

BatchStats BatchAccounting::finish(const std::vector<TaskResult>& results,
                                   const BatchCounts& counts) {
  // The workers of the results kept: not those of results a quarantine voided, nor the
  // master's own checks, nor a task given up.
  std::set<std::string> workers;
  for (const TaskResult& result : results) {
    stats_.evaluation_s += result.wall_time_s;
    if (!result.worker.empty() && result.worker != master_worker) workers.insert(result.worker);
  }
  stats_.workers_seen = static_cast<int>(workers.size());
  stats_.tasks_resent = counts.resent;
  stats_.backups_sent = counts.backups_sent;
  stats_.backups_won = counts.backups_won;
  return stats_;
}

}  // namespace evocpg::dds

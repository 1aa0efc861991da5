#include "core/dist/batch_accounting.hpp"

namespace evocpg::dist {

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
    case DdsEventKind::result_accepted:
      workers_.insert(event.worker_id);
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
  for (const TaskResult& result : results) stats_.evaluation_s += result.wall_time_s;
  stats_.workers_seen = static_cast<int>(workers_.size());
  stats_.tasks_resent = counts.resent;
  stats_.backups_sent = counts.backups_sent;
  stats_.backups_won = counts.backups_won;
  return stats_;
}

}  // namespace evocpg::dist

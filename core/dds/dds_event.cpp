#include "core/dds/dds_event.hpp"

namespace evocpg::dds {

std::string_view to_string(DdsEventKind kind) {
  switch (kind) {
    case DdsEventKind::worker_joined:
      return "worker joined";
    case DdsEventKind::worker_refused:
      return "worker refused";
    case DdsEventKind::worker_left:
      return "worker left";
    case DdsEventKind::worker_lost:
      return "worker lost";
    case DdsEventKind::worker_timed_out:
      return "worker timed out";
    case DdsEventKind::task_sent:
      return "task sent";
    case DdsEventKind::backup_sent:
      return "backup sent";
    case DdsEventKind::task_started:
      return "task started";
    case DdsEventKind::task_requeued:
      return "task re-queued";
    case DdsEventKind::task_returned:
      return "task returned";
    case DdsEventKind::task_failed:
      return "task failed";
    case DdsEventKind::result_accepted:
      return "result accepted";
    case DdsEventKind::result_dropped:
      return "result dropped";
    case DdsEventKind::verification_queued:
      return "verification queued";
    case DdsEventKind::master_check:
      return "master check";
    case DdsEventKind::result_verified:
      return "result verified";
    case DdsEventKind::result_mismatch:
      return "result mismatch";
    case DdsEventKind::worker_quarantined:
      return "worker quarantined";
  }
  return "unknown";
}

}  // namespace evocpg::dds

#include "core/dds/task_losses.hpp"

#include <fmt/format.h>

namespace evocpg::dds {

bool TaskLosses::record(const std::string& worker, bool started, std::string_view why) {
  if (!started) return false;
  lost_on_.insert(worker);
  losses_ += fmt::format("{}{}: {}", losses_.empty() ? "" : "; ", worker, why);
  return true;
}

std::string TaskLosses::failure_reason() const {
  return fmt::format("lost on {} workers: {}", lost_on_.size(), losses_);
}

}  // namespace evocpg::dds

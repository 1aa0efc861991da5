#include "core/dds/cyclone_log.hpp"

#include <dds/dds.h>
#include <spdlog/spdlog.h>

#include <deque>
#include <mutex>
#include <string_view>

namespace evocpg::dds {

namespace {

constexpr std::size_t kWarningsKept = 8;

std::mutex warnings_mutex;
std::deque<std::string> warnings;

void remember(std::string_view message) {
  const std::lock_guard lock(warnings_mutex);
  // A warning Cyclone repeats (one a lost peer) is kept once.
  for (const std::string& kept : warnings) {
    if (kept == message) return;
  }
  warnings.emplace_back(message);
  if (warnings.size() > kWarningsKept) warnings.pop_front();
}

spdlog::level::level_enum level_of(std::uint32_t priority) {
  if ((priority & DDS_LC_FATAL) != 0) return spdlog::level::critical;
  if ((priority & DDS_LC_ERROR) != 0) return spdlog::level::err;
  if ((priority & DDS_LC_WARNING) != 0) return spdlog::level::warn;
  return spdlog::level::info;
}

// On whichever thread of Cyclone's logs; spdlog's default logger is thread-safe.
void log_to_spdlog(void*, const dds_log_data_t* data) {
  std::string_view message(data->message, data->size);
  while (!message.empty() && (message.back() == '\n' || message.back() == '\r')) {
    message.remove_suffix(1);
  }
  const spdlog::level::level_enum level = level_of(data->priority);
  if (level >= spdlog::level::warn) remember(message);
  spdlog::log(level, "Cyclone DDS: {}", message);
}

}  // namespace

CycloneLog::CycloneLog() : previous_mask_(dds_get_log_mask()) {
  std::uint32_t mask = DDS_LC_FATAL | DDS_LC_ERROR | DDS_LC_WARNING;
  if (spdlog::should_log(spdlog::level::info)) mask |= DDS_LC_INFO;
  dds_set_log_mask(mask);
  dds_set_log_sink(log_to_spdlog, nullptr);
}

CycloneLog::~CycloneLog() {
  // Synchronous: once it returns no Cyclone thread is still in log_to_spdlog.
  dds_set_log_sink(nullptr, nullptr);
  dds_set_log_mask(previous_mask_);
}

std::vector<std::string> recent_cyclone_warnings() {
  const std::lock_guard lock(warnings_mutex);
  return {warnings.begin(), warnings.end()};
}

}  // namespace evocpg::dds

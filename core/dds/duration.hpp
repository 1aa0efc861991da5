#pragma once

#include <chrono>

namespace evocpg::dds {

// Seconds as the config gives them (evaluator.lease, timeouts) to the clock's nanoseconds,
// truncated.
inline std::chrono::nanoseconds to_duration(double seconds) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(seconds));
}

}  // namespace evocpg::dds

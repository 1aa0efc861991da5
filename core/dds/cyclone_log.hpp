#pragma once

#include <string>
#include <vector>

namespace evocpg::dds {

// While it lives, what Cyclone DDS logs (its fatal errors, errors, warnings and, when our
// log shows info, its notices) goes through spdlog at the matching level, prefixed
// "Cyclone DDS:", instead of Cyclone's own timestamped lines on stderr. Its traces (the
// Tracing section of a Cyclone configuration) still go where that configuration says.
// One at a time in a process: Cyclone has one log sink.
class CycloneLog {
 public:
  CycloneLog();
  ~CycloneLog();
  CycloneLog(const CycloneLog&) = delete;
  CycloneLog& operator=(const CycloneLog&) = delete;

 private:
  unsigned previous_mask_;
};

// The last warnings and errors Cyclone logged through a CycloneLog (at most a few, oldest
// first), for a message that has to say why DDS may not work: an interface it could not use,
// a peer it refused.
std::vector<std::string> recent_cyclone_warnings();

}  // namespace evocpg::dds

#pragma once

#include <atomic>

namespace evocpg::cli {

// Set by the first SIGINT/SIGTERM once install_stop_handlers() ran: the current generation
// finishes and is committed. A second signal ends the process at once.
extern std::atomic<bool> stop_requested;
void install_stop_handlers();

}  // namespace evocpg::cli
